#include "optics/coated_base_lobe.h"

#include <cmath>
#include <numbers>

#include "core/sampling.h"
#include "optics/fresnel.h"

namespace stokeslux {

namespace {

// Row 0 of the transmission Mueller matrix into the coating at incidence cosine c.
void transmission_row(double ior, double c, double& m00, double& m01) {
  const FresnelTransmission t = fresnel_transmission(ior, c);
  m00 = 0.5 * (t.Ts() + t.Tp());
  m01 = 0.5 * (t.Ts() - t.Tp());
}

}  // namespace

CoatedBaseLobe CoatedBaseLobe::make(double ior, double rho) {
  CoatedBaseLobe l;
  l.ior = ior;
  l.rho = rho;
  // F_e = integral of R_u(mu) 2 mu dmu over [0, 1], midpoint rule (R_u is smooth).
  const int n = 4000;
  double fe = 0;
  for (int i = 0; i < n; ++i) {
    const double mu = (i + 0.5) / n;
    fe += fresnel_amplitudes(ior, mu).unpolarized() * 2 * mu;
  }
  fe /= n;
  l.internal = 1 - (1 - fe) / (ior * ior);
  return l;
}

double CoatedBaseLobe::hint(const SurfaceFrame& sf, const Vec3& dir) const {
  double t00, t01;
  transmission_row(ior, std::fabs(dot(dir, sf.n)), t00, t01);
  return rho * t00 * (1 - internal) / (1 - rho * internal);
}

LobeValue CoatedBaseLobe::eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const {
  if (!same_side(sf, d_in, d_out)) return {};
  double i00, i01, o00, o01;
  transmission_row(ior, std::fabs(dot(d_in, sf.n)), i00, i01);
  // The exit transmission from inside equals the entry one at the outside angle t_o.
  transmission_row(ior, std::fabs(dot(d_out, sf.n)), o00, o01);
  const double k = rho / (std::numbers::pi * ior * ior * (1 - rho * internal));
  LobeValue v;
  v.m(0, 0) = k * o00 * i00;
  v.m(0, 1) = k * o00 * i01;
  v.m(1, 0) = k * o01 * i00;
  v.m(1, 1) = k * o01 * i01;
  v.scalar = v.m(0, 0);
  return v;
}

double CoatedBaseLobe::pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const {
  if (!same_side(sf, dir, next)) return 0;
  return std::fabs(dot(next, sf.n)) / std::numbers::pi;
}

LobeDraw CoatedBaseLobe::sample(const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                                TransportMode mode) const {
  const Vec3 n_out = dot(dir, sf.n) < 0 ? sf.n : -sf.n;
  const Vec3 next = sample_cosine_hemisphere(n_out, u1, u2);
  Vec3 d_in, d_out;
  light_order(dir, next, mode, d_in, d_out);
  const LobeValue f = eval(sf, d_in, d_out);
  // cosine-weighted: |cos| / pdf = pi.
  return {next, std::numbers::pi * f.m, std::numbers::pi * f.scalar, f.scalar > 0};
}

}  // namespace stokeslux
