#pragma once
// Rough reflection by isotropic GGX microfacets (Trowbridge-Reitz; alpha as in Walter et
// al. 2007, `roughness` in scene files), for dielectrics and metals alike
// (docs/materials.md):
//   D(m) = alpha^2 / (pi cos^4 t_m (alpha^2 + tan^2 t_m)^2)
//   G2 = 1 / (1 + Lambda(d_in) + Lambda(d_out)), Lambda = (sqrt(1 + alpha^2 tan^2 t) - 1) / 2
// (Smith's height-correlated masking-shadowing), and the polarized BRDF
//   F(m) D G2 / (4 |cos_i| |cos_o|)
// with F(m) the Fresnel Mueller matrix (eq. 7) at the microfacet m = the half vector, in
// the frames of the plane (d, m), turned into the macro-surface frames on both sides.
// Sampling draws visible normals (Heitz 2018), so a sample's weight is F G2 / G1.
// Reflection only: light refracted into the medium is absorbed.

#include "optics/fresnel.h"
#include "optics/lobe.h"

namespace stokeslux {

struct GgxLobe : LobeDefaults {
  Complex ior{1.5, 0};
  double alpha = 0.3;

  unsigned flags() const { return kReflection; }
  double hint(const SurfaceFrame& sf, const Vec3& dir) const;
  LobeValue eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const;
  double pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const;
  LobeDraw sample(const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                  TransportMode mode) const;

  double D(double cos_m) const;
  double lambda(double cos_t) const;
};

}  // namespace stokeslux
