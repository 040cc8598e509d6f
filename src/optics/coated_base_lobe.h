#pragma once
// The diffuse part of glossy paint (`coated_diffuse`): a Lambertian base of albedo rho
// under a smooth dielectric coating of index n. Light enters through the coating (Fresnel
// transmission T(t_i), a Mueller matrix), is depolarized by the base, bounces between the
// base and the coating's underside (internal diffuse reflectance F_i, which includes total
// internal reflection), and leaves through the coating (T(t_o)), which polarizes it:
//   f = rho / (pi n^2 (1 - rho F_i))  T(t_o) . D . T(t_i)
// with D the ideal depolarizer, so only column 0 of T(t_o) and row 0 of T(t_i) survive
// (the structure of the diffuse term of Baek et al. 2018's polarized pBRDF). Energy:
// 1 - F_i = (1 - F_e) / n^2 with F_e the external diffuse (cosine-averaged) Fresnel
// reflectance, so this lobe's albedo is rho T_u(t_i) (1 - F_i) / (1 - rho F_i), which with
// the coating's own reflection R_u(t_i) adds up to at most 1 and to exactly 1 for rho = 1.
// Approximations: the light between base and coating is taken as unpolarized and
// Lambertian (each base reflection depolarizes it), and a rough coating still transmits
// as a smooth one.

#include "optics/lobe.h"

namespace stokeslux {

struct CoatedBaseLobe : LobeDefaults {
  double ior = 1.5;
  double rho = 0.5;
  double internal = 0;  // F_i, set by make()

  static CoatedBaseLobe make(double ior, double rho);

  unsigned flags() const { return kReflection; }
  double hint(const SurfaceFrame& sf, const Vec3& dir) const;
  LobeValue eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const;
  double pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const;
  LobeDraw sample(const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                  TransportMode mode) const;
};

}  // namespace stokeslux
