#pragma once
// A smooth interface between two dielectrics (docs/materials.md): index `outside` on the
// front side (the side the normal points to) and `inside` behind it. A dielectric
// material is two delta lobes, reflection and refraction (Snell), chosen with the
// unpolarized Fresnel reflectance; beyond the critical angle the reflection is total and
// carries the retardance of r_s conj(r_p). The refraction lobe's Mueller matrix is the
// transmission matrix with its eta cos_t / cos_i factor (flux is conserved, R + T = 1);
// radiance also gains (n_t / n_i)^2, applied in TransportMode::radiance only.

#include "optics/fresnel.h"
#include "optics/lobe.h"

namespace stokeslux {

struct DielectricLobe : LobeDefaults {
  double outside = 1, inside = 1.5;
  bool transmission = false;  // false: the reflection lobe

  unsigned flags() const { return (transmission ? kTransmission : kReflection) | kDelta; }
  double hint(const SurfaceFrame& sf, const Vec3& dir) const;
  bool delta_direction(const SurfaceFrame& sf, const Vec3& dir, Vec3& next) const;
  LobeValue delta_value(const SurfaceFrame& sf, const Vec3& d_in, TransportMode mode) const;

  // n_t / n_i for light arriving along d.
  double relative_index(const SurfaceFrame& sf, const Vec3& d) const {
    return dot(d, sf.n) < 0 ? inside / outside : outside / inside;
  }
};

// The refracted direction of unit d through a surface of unit normal n (either side) for
// relative index eta = n_t / n_i; false beyond the critical angle.
bool refract(const Vec3& d, const Vec3& n, double eta, Vec3& out);

}  // namespace stokeslux
