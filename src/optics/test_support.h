#pragma once
// Helpers shared by the optics tests.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mueller.h"
#include "core/rng.h"
#include "core/stokes.h"
#include "optics/material.h"

namespace stokeslux::testing {

inline void expect_mueller_near(const Mueller& a, const Mueller& b, double tol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(a(i, j), b(i, j), tol) << "element (" << i << "," << j << ")";
}

inline Vec3 random_unit(Rng& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * std::numbers::pi * rng.uniform();
  const double r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// A random Stokes vector of intensity L0 and degree of polarization dop.
inline StokesVector random_stokes(Rng& rng, double L0, double dop) {
  const Vec3 axis = random_unit(rng);
  return {L0, L0 * dop * axis.x, L0 * dop * axis.y, L0 * dop * axis.z};
}

// The first delta lobe of a material for light arriving along d_in (its own matrix, without
// the lobe's share), in the frames of optics/interaction.h.
inline LobeValue first_delta(const Material& m, const SurfaceFrame& sf, const Vec3& d_in) {
  for (int k = 0; k < m.count; ++k)
    if (m.lobe_flags(k) & kDelta)
      return std::visit([&](const auto& l) { return l.delta_value(sf, d_in, TransportMode::flux); },
                        m.lobes[k]);
  return {};
}

}  // namespace stokeslux::testing
