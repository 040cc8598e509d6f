#include "scene/photometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stokeslux {

namespace {

constexpr int kGammaCells = 180, kCCells = 360;
constexpr double kDeg = std::numbers::pi / 180;

// Index i with a[i] <= x <= a[i + 1] and the fraction between them; clamps at the ends.
void bracket(const std::vector<double>& a, double x, std::size_t& i, double& f) {
  if (a.size() == 1 || x <= a.front()) {
    i = 0;
    f = 0;
    return;
  }
  if (x >= a.back()) {
    i = a.size() - 2;
    f = 1;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), x) - a.begin()) - 1;
  f = (x - a[i]) / (a[i + 1] - a[i]);
}

}  // namespace

Photometry::Photometry(std::vector<double> c_angles, std::vector<double> gamma_angles,
                       std::vector<std::vector<double>> candela)
    : c_(std::move(c_angles)), gamma_(std::move(gamma_angles)), cd_(std::move(candela)) {
  cell_value_.resize(kGammaCells * kCCells);
  cell_cdf_.resize(kGammaCells * kCCells);
  cell_sample_.resize(kGammaCells * kCCells);
  double sum = 0, sampled = 0;
  for (int g = 0; g < kGammaCells; ++g) {
    // The cell's solid angle: dC * (cos g0 - cos g1).
    const double omega =
        (2 * std::numbers::pi / kCCells) * (std::cos(g * kDeg) - std::cos((g + 1) * kDeg));
    for (int c = 0; c < kCCells; ++c) {
      const double v = intensity(c + 0.5, g + 0.5);
      cell_value_[g * kCCells + c] = v;
      sum += v * omega;
      // A cell whose centre is dark may still emit near its edge (a sharp cut-off): it is
      // sampled by its brightest corner, or forward paths would never leave through it
      // while the emission kernel counts it.
      const double s = v > 0 ? v
                             : std::max({intensity(c, g), intensity(c + 1, g), intensity(c, g + 1),
                                         intensity(c + 1, g + 1)});
      cell_sample_[g * kCCells + c] = s;
      sampled += s * omega;
      cell_cdf_[g * kCCells + c] = sampled;
    }
  }
  flux_ = sum;
  sampled_ = sampled;
}

double Photometry::intensity(double c_deg, double gamma_deg) const {
  if (gamma_deg < gamma_.front() || gamma_deg > gamma_.back()) return 0;
  std::size_t j;
  double fg;
  bracket(gamma_, gamma_deg, j, fg);
  auto along_gamma = [&](std::size_t i) {
    const std::vector<double>& row = cd_[i];
    return row.size() == 1 ? row[0] : row[j] * (1 - fg) + row[j + 1] * fg;
  };
  if (c_.size() == 1) return along_gamma(0);
  // C is periodic: between the last plane and 360 + the first.
  c_deg = std::fmod(std::fmod(c_deg, 360) + 360, 360);
  std::size_t i0, i1;
  double fc;
  if (c_deg >= c_.back() || c_deg < c_.front()) {
    i0 = c_.size() - 1;
    i1 = 0;
    const double span = c_.front() + 360 - c_.back();
    const double dist = c_deg >= c_.back() ? c_deg - c_.back() : c_deg + 360 - c_.back();
    fc = span > 0 ? dist / span : 0;
  } else {
    bracket(c_, c_deg, i0, fc);
    i1 = i0 + 1;
  }
  return along_gamma(i0) * (1 - fc) + along_gamma(i1) * fc;
}

double Photometry::intensity(const Vec3& d) const {
  const double gamma = std::acos(std::clamp(-d.z, -1.0, 1.0)) / kDeg;
  const double c = std::atan2(d.y, d.x) / kDeg;
  return intensity(c, gamma);
}

Vec3 Photometry::sample(double u1, double u2, double& weight) const {
  const double target = u1 * sampled_;
  const std::size_t cell = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(cell_cdf_.begin(), cell_cdf_.end(), target) -
                               cell_cdf_.begin()),
      cell_cdf_.size() - 1);
  const int g = static_cast<int>(cell / kCCells), c = static_cast<int>(cell % kCCells);
  // Uniform in solid angle within the cell: cos(gamma) uniform, C uniform. u1's leftover
  // within the cell gives the second coordinate.
  const double lo = cell ? cell_cdf_[cell - 1] : 0;
  const double frac = cell_cdf_[cell] > lo ? (target - lo) / (cell_cdf_[cell] - lo) : 0.5;
  const double cos_g = std::cos(g * kDeg) + frac * (std::cos((g + 1) * kDeg) - std::cos(g * kDeg));
  const double phi = (c + u2) * kDeg;
  const double sin_g = std::sqrt(std::max(0.0, 1 - cos_g * cos_g));
  const Vec3 d{sin_g * std::cos(phi), sin_g * std::sin(phi), -cos_g};
  // pdf = cell_sample / sampled per steradian; the weight intensity / (flux pdf). Where no
  // centre is dark, sampled == flux and the factor is exactly 1.
  const double v = cell_sample_[cell];
  weight = v > 0 ? intensity(d) / v * (sampled_ / flux_) : 0;
  return d;
}

double Photometry::peak(double& c_deg, double& gamma_deg) const {
  double best = -1;
  for (std::size_t i = 0; i < cd_.size(); ++i)
    for (std::size_t j = 0; j < cd_[i].size(); ++j)
      if (cd_[i][j] > best) {
        best = cd_[i][j];
        c_deg = c_[i];
        gamma_deg = gamma_[j];
      }
  return best;
}

void Photometry::lit_gamma_range(double& lo_deg, double& hi_deg) const {
  const std::size_t n = gamma_.size();
  std::size_t first = n, last = 0;
  for (const std::vector<double>& row : cd_)
    for (std::size_t j = 0; j < row.size(); ++j)
      if (row[j] > 0) {
        // A row of one value holds at every gamma.
        first = std::min(first, row.size() == 1 ? 0 : j);
        last = std::max(last, row.size() == 1 ? n - 1 : j);
      }
  if (first == n) {
    lo_deg = 1;
    hi_deg = 0;
    return;
  }
  lo_deg = gamma_[first > 0 ? first - 1 : 0];
  hi_deg = gamma_[std::min(last + 1, n - 1)];
}

}  // namespace stokeslux
