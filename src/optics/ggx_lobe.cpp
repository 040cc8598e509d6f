#include "optics/ggx_lobe.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "optics/interaction.h"

namespace stokeslux {

double GgxLobe::D(double cos_m) const {
  if (cos_m <= 0) return 0;
  const double a2 = alpha * alpha, c2 = cos_m * cos_m;
  const double t = c2 * (a2 - 1) + 1;  // = cos^2 (alpha^2 + tan^2)
  return a2 / (std::numbers::pi * t * t);
}

double GgxLobe::lambda(double cos_t) const {
  const double c2 = cos_t * cos_t;
  if (c2 <= 0) return 1e300;
  const double tan2 = std::max(0.0, 1 - c2) / c2;
  return 0.5 * (std::sqrt(1 + alpha * alpha * tan2) - 1);
}

double GgxLobe::hint(const SurfaceFrame& sf, const Vec3& dir) const {
  return fresnel_amplitudes(ior, std::fabs(dot(dir, sf.n))).unpolarized();
}

LobeValue GgxLobe::eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const {
  if (!same_side(sf, d_in, d_out)) return {};
  const double ci = std::fabs(dot(d_in, sf.n)), co = std::fabs(dot(d_out, sf.n));
  if (ci == 0 || co == 0) return {};
  const Vec3 side = dot(d_out, sf.n) > 0 ? sf.n : -sf.n;
  const Vec3 sum = d_out - d_in;
  const double len = length(sum);
  if (len == 0) return {};
  const Vec3 m = sum / len;
  const double cos_h = dot(m, side), cos_m = dot(d_out, m);
  if (cos_h <= 0 || cos_m <= 0) return {};
  const double k = D(cos_h) / (4 * ci * co * (1 + lambda(ci) + lambda(co)));
  const FresnelAmplitudes a = fresnel_amplitudes(ior, cos_m);
  // eq. 7 holds in the microfacet's plane-of-incidence frames (axis d x m, the same for
  // d_in and its mirror image d_out); turn the macro frames into those and back.
  const Vec3 s_micro = plane_of_incidence_axis(d_in, m, sf.tangent);
  const Mueller macro =
      reframe(fresnel_mueller(a), d_in, s_micro, sf.axis(d_in), d_out, s_micro, sf.axis(d_out));
  return {k * macro, k * a.unpolarized()};
}

double GgxLobe::pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const {
  if (!same_side(sf, dir, next)) return 0;
  const Vec3 v = -dir;
  const Vec3 side = dot(v, sf.n) > 0 ? sf.n : -sf.n;
  const double cos_v = dot(v, side);
  const Vec3 sum = v + next;
  const double len = length(sum);
  if (cos_v <= 0 || len == 0) return 0;
  const Vec3 m = sum / len;
  // Visible normals D_v(m) = G1(v) max(0, v.m) D(m) / cos_v, and dnext = 4 |v.m| dm.
  if (dot(v, m) <= 0) return 0;
  return D(dot(m, side)) / (4 * cos_v * (1 + lambda(cos_v)));
}

LobeDraw GgxLobe::sample(const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                         TransportMode mode) const {
  const Vec3 v = -dir;
  const Vec3 side = dot(v, sf.n) > 0 ? sf.n : -sf.n;
  Vec3 t, b;
  orthonormal_basis(side, t, b);
  const Vec3 vl{dot(v, t), dot(v, b), dot(v, side)};
  if (vl.z <= 0) return {};
  // Heitz 2018: the visible hemisphere of the stretched configuration.
  const Vec3 vh = normalize(Vec3{alpha * vl.x, alpha * vl.y, vl.z});
  const double lensq = vh.x * vh.x + vh.y * vh.y;
  const Vec3 T1 = lensq > 0 ? Vec3{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3{1, 0, 0};
  const Vec3 T2 = cross(vh, T1);
  const double r = std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
  const double t1 = r * std::cos(phi);
  const double s = 0.5 * (1 + vh.z);
  const double t2 = (1 - s) * std::sqrt(std::max(0.0, 1 - t1 * t1)) + s * r * std::sin(phi);
  const Vec3 nh = t1 * T1 + t2 * T2 + std::sqrt(std::max(0.0, 1 - t1 * t1 - t2 * t2)) * vh;
  const Vec3 ml = normalize(Vec3{alpha * nh.x, alpha * nh.y, std::max(1e-12, nh.z)});
  const Vec3 m = ml.x * t + ml.y * b + ml.z * side;
  const Vec3 next = 2 * dot(v, m) * m - v;
  if (dot(next, side) <= 0) return {};  // masked: the path leaves into the surface
  const double p = pdf(sf, dir, next);
  if (p <= 0) return {};
  Vec3 d_in, d_out;
  light_order(dir, next, mode, d_in, d_out);
  const LobeValue f = eval(sf, d_in, d_out);
  const double w = std::fabs(dot(next, sf.n)) / p;
  return {next, w * f.m, w * f.scalar, f.scalar > 0};
}

}  // namespace stokeslux
