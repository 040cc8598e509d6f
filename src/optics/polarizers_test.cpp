#include "optics/polarizers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "optics/test_support.h"

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Polarizer, MalusLawForRandomAngles) {
  Rng rng(11, 0);
  for (int trial = 0; trial < 500; ++trial) {
    const double t1 = kPi * rng.uniform(), t2 = kPi * rng.uniform();
    const StokesVector unpolarized{1, 0, 0, 0};
    const StokesVector out = linear_polarizer(t2) * (linear_polarizer(t1) * unpolarized);
    EXPECT_NEAR(out[0], 0.5 * std::pow(std::cos(t2 - t1), 2), 1e-14);
  }
}

TEST(Polarizer, PassesLightAlongItsAxisAndBlocksTheCrossedState) {
  const double t = 0.3;
  const StokesVector along{1, std::cos(2 * t), std::sin(2 * t), 0};
  const StokesVector crossed{1, -std::cos(2 * t), -std::sin(2 * t), 0};
  EXPECT_NEAR((linear_polarizer(t) * along)[0], 1, 1e-15);
  EXPECT_NEAR((linear_polarizer(t) * crossed)[0], 0, 1e-15);
}

TEST(Retarder, QuarterWaveAt45MakesLinearLightCircular) {
  const StokesVector x_linear{1, 1, 0, 0};
  const StokesVector out = linear_retarder(kPi / 4, kPi / 2) * x_linear;
  EXPECT_NEAR(out[0], 1, 1e-15);
  EXPECT_NEAR(out[1], 0, 1e-15);
  EXPECT_NEAR(out[2], 0, 1e-15);
  EXPECT_NEAR(std::fabs(out[3]), 1, 1e-15);
}

TEST(Retarder, HalfWaveMirrorsLinearPolarizationAboutItsAxis) {
  const double axis = 0.2, pol = 0.7;
  const StokesVector in{1, std::cos(2 * pol), std::sin(2 * pol), 0};
  const StokesVector out = linear_retarder(axis, kPi) * in;
  const double mirrored = 2 * axis - pol;
  EXPECT_NEAR(out[1], std::cos(2 * mirrored), 1e-14);
  EXPECT_NEAR(out[2], std::sin(2 * mirrored), 1e-14);
}

TEST(Retarder, IsLosslessAndKeepsFullPolarization) {
  Rng rng(12, 0);
  for (int trial = 0; trial < 200; ++trial) {
    const StokesVector in = testing::random_stokes(rng, 1, 1);
    const StokesVector out = linear_retarder(kPi * rng.uniform(), 2 * kPi * rng.uniform()) * in;
    EXPECT_NEAR(out[0], 1, 1e-15);
    EXPECT_NEAR(out[1] * out[1] + out[2] * out[2] + out[3] * out[3], 1, 1e-13);
  }
}

}  // namespace
}  // namespace stokeslux
