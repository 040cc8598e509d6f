#include "core/stokes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace stokeslux {
namespace {

Vec3 random_unit(Rng& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * std::numbers::pi * rng.uniform();
  const double r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

TEST(Stokes, FrameChangeMatchesRotatorOfTheAngleBetweenAxes) {
  const Frame f{{0, 0, 1}, {1, 0, 0}};
  const Stokes s{{1, 0.2, 0.3, 0.4}, f};
  const double phi = 0.6;
  const Vec3 new_ref{std::cos(phi), std::sin(phi), 0};  // x turned towards y by phi
  const Stokes r = s.in_frame(new_ref);
  const StokesVector expected = rotator(phi) * s.L;
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(r.L[i], expected[i], 1e-15);
  EXPECT_NEAR(rotation_angle(f, new_ref), phi, 1e-15);
}

TEST(Stokes, LightPolarizedAlongTheNewAxisReadsFullyPositiveL1) {
  const Frame f{{0, 0, 1}, {1, 0, 0}};
  const double phi = 0.4;
  // Linear polarization at angle phi from x: L1 = cos 2phi, L2 = sin 2phi.
  const Stokes s{{1, std::cos(2 * phi), std::sin(2 * phi), 0}, f};
  const Stokes r = s.in_frame({std::cos(phi), std::sin(phi), 0});
  EXPECT_NEAR(r.L[1], 1, 1e-15);
  EXPECT_NEAR(r.L[2], 0, 1e-15);
}

TEST(Stokes, RotatingToAnotherFrameAndBackRestoresTheVector) {
  Rng rng(7, 0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 d = random_unit(rng);
    const Frame f = make_frame(d, random_unit(rng));
    const Vec3 other = perpendicular_to(d, random_unit(rng));
    const Stokes s{{1.5, rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5}, f};
    const Stokes back = s.in_frame(other).in_frame(f.ref);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(back.L[i], s.L[i], 1e-12);
    EXPECT_EQ(s.in_frame(other).L[0], s.L[0]);  // L0 never changes
  }
}

TEST(Stokes, DegreeOfPolarization) {
  const Frame f{{0, 0, 1}, {1, 0, 0}};
  EXPECT_DOUBLE_EQ((Stokes{{2, 0, 0, 2}, f}).degree_of_polarization(), 1);
  EXPECT_DOUBLE_EQ((Stokes{{2, 0.6, 0.8, 0}, f}).degree_of_polarization(), 0.5);
  EXPECT_EQ(unpolarized(3, f).degree_of_polarization(), 0);
}

}  // namespace
}  // namespace stokeslux
