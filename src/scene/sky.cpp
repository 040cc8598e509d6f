#include "scene/sky.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/frame.h"

namespace stokeslux {

namespace {
constexpr double kPi = std::numbers::pi;
// The sampling table: equal solid-angle cells, kAzimuths around the horizon by kHeights in
// cos Z; each cell is sampled by the largest of kSub x kSub values at its sub-cells' centres
// (the weights L / pdf then stay bounded), and their mean is the quadrature of the integrals.
constexpr int kAzimuths = 256, kHeights = 128, kSub = 3;
}  // namespace

CieSkyParameters cie_sky_parameters(int type) {
  // ISO 15469:2004 / CIE S 011/E:2003, table 1: six gradation groups (a, b) and six
  // indicatrix groups (c, d, e) combined into the 15 types.
  static const double gradation[6][2] = {{4.0, -0.70},  {1.1, -0.8},   {0.0, -1.0},
                                         {-1.0, -0.55}, {-1.0, -0.32}, {-1.0, -0.15}};
  static const double indicatrix[6][3] = {{0, -1.0, 0.00},  {2, -1.5, 0.15},  {5, -2.5, 0.30},
                                          {10, -3.0, 0.45}, {16, -3.0, 0.30}, {24, -2.8, 0.15}};
  static const int groups[15][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}, {2, 3},
                                    {3, 1}, {3, 2}, {3, 3}, {4, 3}, {4, 4}, {5, 4}, {5, 5}};
  if (type < 1 || type > 15) throw std::invalid_argument("CIE sky types are 1 to 15");
  const double* g = gradation[groups[type - 1][0]];
  const double* i = indicatrix[groups[type - 1][1]];
  return {g[0], g[1], i[0], i[1], i[2]};
}

Sky::Sky(const SkySettings& s) : s_(s) {
  s_.up = normalize(s_.up);
  // Any basis of the horizon serves the table; the sun's azimuth is not needed here.
  orthonormal_basis(s_.up, east_, north_);
  if (s_.model == SkyModel::cie_general) {
    if (!s_.sun) throw std::invalid_argument("a CIE general sky needs the sun's position");
    p_ = cie_sky_parameters(s_.cie_type);
    const double zs = std::acos(std::clamp(dot(*s_.sun, s_.up), -1.0, 1.0));
    const double f_zenith = 1 + p_.c * (std::exp(p_.d * zs) - std::exp(p_.d * kPi / 2)) +
                            p_.e * std::cos(zs) * std::cos(zs);
    norm_ = f_zenith * (1 + p_.a * std::exp(p_.b));
  }
  // The shapes alive, by their settings: a new Sky of a known shape shares its table.
  static std::mutex lock;
  static std::map<std::vector<double>, std::weak_ptr<const Shape>> shapes;
  const Vec3 sun = s_.sun.value_or(Vec3{0, 0, 0});
  const std::vector<double> key = {static_cast<double>(s_.model),
                                   static_cast<double>(s_.cie_type),
                                   s_.sun ? 1.0 : 0.0,
                                   sun.x,
                                   sun.y,
                                   sun.z,
                                   s_.up.x,
                                   s_.up.y,
                                   s_.up.z};
  {
    const std::lock_guard<std::mutex> hold(lock);
    shape_ = shapes[key].lock();
  }
  if (!shape_) {
    shape_ = make_shape();
    const std::lock_guard<std::mutex> hold(lock);
    shapes[key] = shape_;
    for (auto it = shapes.begin(); it != shapes.end();)
      it = it->second.expired() ? shapes.erase(it) : std::next(it);
  }
}

std::shared_ptr<const Sky::Shape> Sky::make_shape() const {
  auto shape = std::make_shared<Shape>();
  std::vector<double> cells(static_cast<std::size_t>(kAzimuths) * kHeights);
  double sum = 0, sum_cos = 0;
  for (int y = 0; y < kHeights; ++y)
    for (int x = 0; x < kAzimuths; ++x) {
      double most = 0;
      for (int j = 0; j < kSub; ++j)
        for (int i = 0; i < kSub; ++i) {
          const double cx = (x + (i + 0.5) / kSub) / kAzimuths;
          const double cy = (y + (j + 0.5) / kSub) / kHeights;
          const double l = relative_luminance(direction(cx, cy));
          most = std::max(most, l);
          sum += l;
          sum_cos += l * cy;
        }
      cells[static_cast<std::size_t>(y) * kAzimuths + x] = most;
    }
  // Each sub-cell spans 2 pi / (kAzimuths kHeights kSub^2) sr.
  const double cell = 2 * kPi / (static_cast<double>(kAzimuths) * kHeights * kSub * kSub);
  shape->integral = sum * cell;
  shape->horizontal = sum_cos * cell;
  shape->table = Distribution2D(std::move(cells), kAzimuths, kHeights);
  return shape;
}

Vec3 Sky::direction(double x, double y) const {
  const double cz = y, sz = std::sqrt(std::max(0.0, 1 - cz * cz));
  const double phi = 2 * kPi * x;
  return sz * std::cos(phi) * east_ + sz * std::sin(phi) * north_ + cz * s_.up;
}

double Sky::relative_luminance(const Vec3& w) const {
  const double cz = dot(w, s_.up);
  if (!(cz > 0)) return 0;
  switch (s_.model) {
    case SkyModel::uniform:
      return 1;
    case SkyModel::cie_overcast:
      return (1 + 2 * cz) / 3;
    case SkyModel::cie_general: {
      const double chi = std::acos(std::clamp(dot(w, *s_.sun), -1.0, 1.0));
      const double cchi = std::cos(chi);
      const double f =
          1 + p_.c * (std::exp(p_.d * chi) - std::exp(p_.d * kPi / 2)) + p_.e * cchi * cchi;
      const double phi = 1 + p_.a * std::exp(p_.b / cz);
      return f * phi / norm_;
    }
  }
  return 0;
}

double Sky::degree_of_polarization(const Vec3& w) const {
  if (!s_.sun || !(s_.dop_max > 0) || !(dot(w, s_.up) > 0)) return 0;
  const double c = std::clamp(dot(w, *s_.sun), -1.0, 1.0);
  return s_.dop_max * (1 - c * c) / (1 + c * c);
}

Stokes Sky::stokes(const Vec3& w, double amount) const {
  const double p = degree_of_polarization(w);
  if (!(p > 0)) return unpolarized(amount, make_frame(-w, s_.up));
  // The field is perpendicular to the plane of the sun, w and the observer: along sun x w.
  const Frame f = make_frame(-w, cross(*s_.sun, w));
  return {{amount, p * amount, 0, 0}, f};
}

Vec3 Sky::sample(double u1, double u2, double& pdf) const {
  double x, y, p;
  shape_->table.sample(u1, u2, x, y, p);
  pdf = p / (2 * kPi);  // the square's unit area spans 2 pi sr
  return direction(x, y);
}

double Sky::pdf(const Vec3& w) const {
  const double cz = dot(w, s_.up);
  if (!(cz > 0)) return 0;
  double phi = std::atan2(dot(w, north_), dot(w, east_));
  if (phi < 0) phi += 2 * kPi;
  return shape_->table.pdf(phi / (2 * kPi), cz) / (2 * kPi);
}

}  // namespace stokeslux
