#include "scene/portals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/sampling.h"
#include "scene/lights.h"

namespace stokeslux {

Portal Portal::of(const Primitive& body) {
  Portal p;
  p.center = body.center;
  p.u_axis = body.u_axis;
  p.v_axis = body.v_axis;
  if (body.kind == ShapeKind::rect) {
    p.shape = Shape::rect;
    p.normal = normalize(cross(body.u_axis, body.v_axis));
    p.half_u = body.half_u;
    p.half_v = body.half_v;
    p.area = 4 * body.half_u * body.half_v;
  } else {
    p.shape = Shape::disc;
    p.normal = body.normal;
    p.radius = body.radius;
    p.area = std::numbers::pi * body.radius * body.radius;
  }
  return p;
}

Portal Portal::triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  Portal p;
  p.shape = Shape::triangle;
  p.corner = a;
  p.u_axis = b - a;
  p.v_axis = c - a;
  const Vec3 n = cross(p.u_axis, p.v_axis);
  p.area = 0.5 * length(n);
  p.normal = p.area > 0 ? normalize(n) : Vec3{0, 0, 1};
  p.center = (a + b + c) / 3.0;
  return p;
}

Vec3 Portal::sample(double u1, double u2) const {
  switch (shape) {
    case Shape::rect:
      return center + (2 * u1 - 1) * half_u * u_axis + (2 * u2 - 1) * half_v * v_axis;
    case Shape::disc: {
      double x, y;
      sample_unit_disc(u1, u2, x, y);
      return center + radius * (x * u_axis + y * v_axis);
    }
    case Shape::triangle: {
      const double s = std::sqrt(u1);
      return corner + s * (1 - u2) * u_axis + s * u2 * v_axis;
    }
  }
  return center;
}

double Portal::crossing(const Vec3& o, const Vec3& d) const {
  const double denom = dot(d, normal);
  if (denom == 0) return 0;
  const double t = dot((shape == Shape::triangle ? corner : center) - o, normal) / denom;
  if (!(t > 0) || !std::isfinite(t)) return 0;
  const Vec3 p = o + t * d;
  switch (shape) {
    case Shape::rect: {
      const Vec3 r = p - center;
      return std::fabs(dot(r, u_axis)) <= half_u && std::fabs(dot(r, v_axis)) <= half_v ? t : 0;
    }
    case Shape::disc:
      return length_squared(p - center) <= radius * radius ? t : 0;
    case Shape::triangle: {
      // Barycentric coordinates of p in the plane of the edges u_axis, v_axis.
      const Vec3 r = p - corner;
      const double uu = dot(u_axis, u_axis), uv = dot(u_axis, v_axis), vv = dot(v_axis, v_axis);
      const double ru = dot(r, u_axis), rv = dot(r, v_axis);
      const double det = uu * vv - uv * uv;
      if (!(det > 0)) return 0;
      const double b = (vv * ru - uv * rv) / det, c = (uu * rv - uv * ru) / det;
      return b >= 0 && c >= 0 && b + c <= 1 ? t : 0;
    }
  }
  return 0;
}

double Portal::reach() const {
  switch (shape) {
    case Shape::rect:
      return std::hypot(half_u, half_v);
    case Shape::disc:
      return radius;
    case Shape::triangle:
      return std::max({length(corner - center), length(corner + u_axis - center),
                       length(corner + v_axis - center)});
  }
  return 0;
}

void PortalSet::assign(std::vector<Portal> candidates) {
  std::erase_if(candidates, [](const Portal& p) { return !(p.area > 0); });
  if (candidates.size() > kMaxPortals) {
    // The largest; ties in the order given (the scene's), so the choice is reproducible.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Portal& a, const Portal& b) { return a.area > b.area; });
    candidates.resize(kMaxPortals);
  }
  portals_ = std::move(candidates);
}

bool PortalSet::serve_from(const Light& light) const {
  return !portals_.empty() && light.kind == LightKind::sky;
}

double PortalSet::weight_from(const Portal& p, const Vec3& x) const {
  const Vec3 d = p.center - x;
  const double d2 = length_squared(d);
  const double facing = d2 > 0 ? std::fabs(dot(d, p.normal)) / std::sqrt(d2) : 1.0;
  return p.area * (facing + 0.1) / (d2 + p.area);
}

double PortalSet::portal_pdf(const Vec3& x, const Vec3& w, const double* weight,
                             double total) const {
  // Each portal the ray crosses could have given w: its choice times a uniform point's
  // density per steradian, t^2 / (area |cos|).
  double sum = 0;
  for (std::size_t k = 0; k < portals_.size(); ++k) {
    const Portal& p = portals_[k];
    const double t = p.crossing(x, w);
    if (t > 0) sum += weight[k] * t * t / (p.area * std::fabs(dot(w, p.normal)));
  }
  return total > 0 ? sum / total : 0;
}

double PortalSet::weights_from(const Vec3& x, double* weight) const {
  double total = 0;
  for (std::size_t k = 0; k < portals_.size(); ++k)
    total += weight[k] = weight_from(portals_[k], x);
  return total;
}

Vec3 PortalSet::aim(const Light& light, const Vec3& x, const Vec3& table_w, double u1, double u2,
                    double u3, double u4, double& pdf) const {
  std::array<double, kMaxPortals> weight;
  const double total = weights_from(x, weight.data());
  Vec3 w = table_w;
  if (u3 < kPortalFraction) {
    double target = u4 * total;
    std::size_t k = 0;
    for (; k + 1 < portals_.size(); ++k) {
      target -= weight[k];
      if (target < 0) break;
    }
    const Vec3 to = portals_[k].sample(u1, u2) - x;
    const double d = length(to);
    if (!(d > 0)) {
      pdf = 0;
      return w;
    }
    w = to / d;
  }
  pdf = mixture(light, portal_pdf(x, w, weight.data(), total), w);
  return w;
}

double PortalSet::mixture(const Light& light, double portal_pdf, const Vec3& w) const {
  return kPortalFraction * portal_pdf + (1 - kPortalFraction) * light.pdf_incoming(w);
}

double PortalSet::pdf(const Light& light, const Vec3& x, const Vec3& w) const {
  std::array<double, kMaxPortals> weight;
  const double total = weights_from(x, weight.data());
  return mixture(light, portal_pdf(x, w, weight.data(), total), w);
}

double PortalSet::projected_area(const Vec3& d) const {
  double s = 0;
  for (const Portal& p : portals_)
    s += p.area * std::fabs(dot(d, p.normal));
  return s;
}

int PortalSet::crossings(const Vec3& p, const Vec3& d) const {
  int n = 0;
  for (const Portal& q : portals_)
    if (q.crossing(p, d) > 0) ++n;
  return n;
}

bool PortalSet::sample_line(const Vec3& d, double total, double u_pick, double u1, double u2,
                            Vec3& through) const {
  if (!(total > 0)) return false;
  double target = u_pick * total;
  std::size_t k = 0;
  for (; k + 1 < portals_.size(); ++k) {
    target -= portals_[k].area * std::fabs(dot(d, portals_[k].normal));
    if (target < 0) break;
  }
  through = portals_[k].sample(u1, u2);
  return true;
}

}  // namespace stokeslux
