#pragma once
// Specular reflection in the mirror direction of eq. 6, on either side of the surface:
// Fresnel reflection off a medium of (complex) index `ior` (eq. 7; the back of the medium
// is opaque), or a polarization-neutral mirror of constant reflectance (the Mueller matrix
// of a perfect conductor, r_s = -1, r_p = 1, times the reflectance).

#include <cmath>

#include "optics/fresnel.h"
#include "optics/lobe.h"

namespace stokeslux {

struct SpecularLobe : LobeDefaults {
  enum class Model { fresnel, mirror };
  Model model = Model::fresnel;
  Complex ior{1.5, 0};
  double reflectance = 1;  // Model::mirror

  unsigned flags() const { return kReflection | kDelta; }

  bool delta_direction(const SurfaceFrame& sf, const Vec3& dir, Vec3& next) const {
    next = reflect(dir, sf.n);
    return true;
  }
  LobeValue delta_value(const SurfaceFrame& sf, const Vec3& d_in, TransportMode) const {
    return at_cosine(std::fabs(dot(d_in, sf.n)));
  }
  double hint(const SurfaceFrame& sf, const Vec3& dir) const {
    return at_cosine(std::fabs(dot(dir, sf.n))).scalar;
  }

  LobeValue at_cosine(double cos_i) const {
    if (model == Model::mirror) return {reflectance * Mueller::diagonal(1, 1, -1, -1), reflectance};
    const FresnelAmplitudes a = fresnel_amplitudes(ior, cos_i);
    return {fresnel_mueller(a), a.unpolarized()};
  }
};

}  // namespace stokeslux
