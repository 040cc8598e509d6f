#pragma once
// Warping uniform numbers into directions and points.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/vec3.h"

namespace stokeslux {

// Cosine-weighted direction on the hemisphere around unit n (pdf cos(theta) / pi), from
// Malley's method on a uniform disc point. The direction is never below the surface.
inline Vec3 sample_cosine_hemisphere(const Vec3& n, double u1, double u2) {
  const double r = std::sqrt(u1);
  const double phi = 2 * std::numbers::pi * u2;
  const double z = std::sqrt(std::max(0.0, 1 - u1));
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  return r * std::cos(phi) * t + r * std::sin(phi) * b + z * n;
}

// Uniform point on the unit disc (area density 1 / pi), by the polar map.
inline void sample_unit_disc(double u1, double u2, double& x, double& y) {
  const double r = std::sqrt(u1);
  const double phi = 2 * std::numbers::pi * u2;
  x = r * std::cos(phi);
  y = r * std::sin(phi);
}

}  // namespace stokeslux
