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
  // A real index below 1 beyond the critical angle: the root on the positive imaginary
  // axis (the k -> 0+ limit of an absorbing medium), stated rather than left to the sign
  // of a zero imaginary part.
  const Complex n2 = n * n;
  const Complex n_cos_t = n.imag() == 0 && n2.real() < sin2
                              ? Complex(0, std::sqrt(sin2 - n2.real()))
                              : std::sqrt(n2 - sin2);
  const Complex n2_ci = n2 * ci;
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

FresnelTransmission fresnel_transmission(double eta, double cos_incidence) {
  FresnelTransmission t;
  const double ci = std::clamp(cos_incidence, 0.0, 1.0);
  const double sin2_t = (1 - ci * ci) / (eta * eta);
  if (sin2_t >= 1 || ci == 0) {
    t.total = true;
    return t;
  }
  t.cos_t = std::sqrt(1 - sin2_t);
  t.ts = 2 * ci / (ci + eta * t.cos_t);
  t.tp = 2 * ci / (eta * ci + t.cos_t);
  t.factor = eta * t.cos_t / ci;
  return t;
}

Mueller diagonal_jones_mueller(Complex a_s, Complex a_p, double factor) {
  const double Ts = factor * std::norm(a_s), Tp = factor * std::norm(a_p);
  const Complex cs = factor * a_s * std::conj(a_p);
  Mueller m;
  m(0, 0) = m(1, 1) = 0.5 * (Ts + Tp);
  m(0, 1) = m(1, 0) = 0.5 * (Ts - Tp);
  m(2, 2) = m(3, 3) = cs.real();
  m(2, 3) = cs.imag();
  m(3, 2) = -cs.imag();
  return m;
}

Mueller fresnel_transmission_mueller(const FresnelTransmission& t) {
  if (t.total) return Mueller::zero();
  return diagonal_jones_mueller(t.ts, t.tp, t.factor);
}

Mueller fresnel_mueller(const FresnelAmplitudes& a) {
  return diagonal_jones_mueller(a.rs, a.rp, 1);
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
