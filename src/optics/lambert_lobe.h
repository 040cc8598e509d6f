#pragma once
// The Lambertian lobe (docs/physics.md): an ideal depolarizer of reflectance rho, BRDF
// rho / pi, sampled cosine-weighted on the side the path arrives from.

#include <cmath>
#include <numbers>

#include "core/sampling.h"
#include "optics/lobe.h"

namespace stokeslux {

struct LambertLobe : LobeDefaults {
  double rho = 0;

  unsigned flags() const { return kReflection; }
  double hint(const SurfaceFrame&, const Vec3&) const { return rho; }

  LobeValue eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const {
    if (!same_side(sf, d_in, d_out)) return {};
    const double f = rho / std::numbers::pi;
    return {depolarizer(f), f};
  }
  double pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const {
    if (!same_side(sf, dir, next)) return 0;
    return std::fabs(dot(next, sf.n)) / std::numbers::pi;
  }
  // f |cos| / pdf = rho whichever way the path runs.
  LobeDraw sample(const SurfaceFrame& sf, const Vec3& dir, double u1, double u2,
                  TransportMode) const {
    const Vec3 n_out = dot(dir, sf.n) < 0 ? sf.n : -sf.n;
    return {sample_cosine_hemisphere(n_out, u1, u2), depolarizer(rho), rho, rho > 0};
  }
};

}  // namespace stokeslux
