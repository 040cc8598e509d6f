#include "optics/fresnel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stokeslux {

FresnelAmplitudes fresnel_amplitudes(Complex n, double cos_incidence) {
  const double ci = std::clamp(cos_incidence, 0.0, 1.0);
  const double sin2 = 1 - ci * ci;
  // n cos t_t = sqrt(n^2 - sin^2 t). The principal root has Im >= 0, so the transmitted
  // wave decays into an absorbing medium, and Re >= 0 for a dielectric.
  const Complex n_cos_t = std::sqrt(n * n - sin2);
  const Complex n2_ci = n * n * ci;
  // Both denominators vanish only for n = 1 at grazing incidence, where there is no
  // interface to reflect from: the limit of r is 0 there.
  // num conj(den) / |den|^2: the library's complex division guards against overflow and
  // infinities that cannot occur here, at several times the cost.
  auto ratio = [](Complex num, Complex den) {
    const double d2 = std::norm(den);
    return d2 == 0 ? Complex(0) : num * std::conj(den) / d2;
  };
  FresnelAmplitudes a;
  a.rs = ratio(ci - n_cos_t, ci + n_cos_t);
  // r_p multiplied through by n: (n^2 cos t - n cos t_t) / (n^2 cos t + n cos t_t).
  a.rp = ratio(n2_ci - n_cos_t, n2_ci + n_cos_t);
  return a;
}

Mueller fresnel_mueller(const FresnelAmplitudes& a) {
  const double Rs = a.Rs(), Rp = a.Rp();
  const Complex cs = a.rs * std::conj(a.rp);
  Mueller m;
  m(0, 0) = m(1, 1) = 0.5 * (Rs + Rp);
  m(0, 1) = m(1, 0) = 0.5 * (Rs - Rp);
  m(2, 2) = m(3, 3) = cs.real();
  m(2, 3) = cs.imag();
  m(3, 2) = -cs.imag();
  return m;
}

double brewster_angle(Complex n) {
  if (n.imag() == 0) return std::atan(n.real());
  // R_p(theta) has a single minimum on (0, pi/2): golden-section search to full precision.
  const double g = (std::sqrt(5.0) - 1) / 2;
  double lo = 0, hi = std::numbers::pi / 2;
  auto rp = [&](double t) { return fresnel_amplitudes(n, std::cos(t)).Rp(); };
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = rp(x1), f2 = rp(x2);
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = rp(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = rp(x2);
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace stokeslux
