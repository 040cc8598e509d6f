#pragma once
// For tests: the sky's formulas written out a second time, independently of scene/sky.cpp
// (its tables and quadrature), as references.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/vec3.h"
#include "scene/sky.h"

namespace stokeslux::testing {

// Towards azimuth az (degrees from north = +y through east = +x) at altitude alt (degrees).
inline Vec3 towards(double az, double alt) {
  const double a = az * std::numbers::pi / 180, h = alt * std::numbers::pi / 180;
  return {std::cos(h) * std::sin(a), std::cos(h) * std::cos(a), std::sin(h)};
}

// L / L_z of CIE general sky `type` towards w, the sun towards `sun` (z up).
inline double general_sky_relative(int type, const Vec3& w, const Vec3& sun) {
  constexpr double kPi = std::numbers::pi;
  const CieSkyParameters p = cie_sky_parameters(type);
  const auto f = [&](double chi) {
    return 1 + p.c * (std::exp(p.d * chi) - std::exp(p.d * kPi / 2)) +
           p.e * std::cos(chi) * std::cos(chi);
  };
  const auto phi = [&](double z) { return 1 + p.a * std::exp(p.b / std::cos(z)); };
  if (w.z <= 0) return 0;
  const double z = std::acos(std::min(1.0, w.z)), zs = std::acos(std::clamp(sun.z, -1.0, 1.0));
  const double chi = std::acos(std::clamp(dot(w, sun), -1.0, 1.0));
  return f(chi) * phi(z) / (f(zs) * phi(0));
}

// Horizontal illuminance / L_z of CIE general sky `type`, the sun due south at
// `sun_altitude` degrees: a midpoint rule in zenith angle and azimuth.
inline double general_sky_ratio(int type, double sun_altitude) {
  constexpr double kPi = std::numbers::pi;
  const Vec3 sun = towards(180, sun_altitude);
  const int nz = 300, na = 600;
  double sum = 0;
  for (int i = 0; i < nz; ++i) {
    const double z = (i + 0.5) / nz * kPi / 2;
    for (int j = 0; j < na; ++j) {
      const double az = (j + 0.5) / na * 360;
      sum += general_sky_relative(type, towards(az, 90 - z * 180 / kPi), sun) * std::cos(z) *
             std::sin(z);
    }
  }
  return sum * (kPi / 2 / nz) * (2 * kPi / na);
}

}  // namespace stokeslux::testing
