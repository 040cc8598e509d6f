#include "optics/material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "optics/mixture.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;
const Vec3 kUp{0, 0, 1};
const Vec3 kDown45 = normalize(Vec3{1, 0, -1});
const SurfaceFrame kFloor = SurfaceFrame::from_normal(kUp);

double brdf(const Material& m, const Vec3& d_in, const Vec3& d_out) {
  return m.eval(kFloor, d_in, d_out).scalar;
}
// The delta lobe's own matrix (without its share) at incidence cosine c.
LobeValue specular(const Material& m, double c) {
  const Vec3 d_in = normalize(Vec3{std::sqrt(1 - c * c), 0, -c});
  for (int k = 0; k < m.count; ++k)
    if (m.lobe_flags(k) & kDelta)
      return std::visit(
          [&](const auto& l) { return l.delta_value(kFloor, d_in, TransportMode::flux); },
          m.lobes[k]);
  return {};
}
BxdfSample sample(const Material& m, const Vec3& d, double u0, double u1, double u2) {
  return m.sample(kFloor, d, u0, u1, u2, TransportMode::flux);
}

TEST(Material, LambertBrdfIsRhoOverPiForReflectionOnly) {
  const Material m = Material::lambert(0.7);
  EXPECT_FALSE(m.has_delta());
  EXPECT_TRUE(m.has_nondelta());
  EXPECT_DOUBLE_EQ(brdf(m, kDown45, kUp), 0.7 / kPi);
  EXPECT_DOUBLE_EQ(m.eval(kFloor, kDown45, kUp).m(0, 0), 0.7 / kPi);
  EXPECT_EQ(m.eval(kFloor, kDown45, kUp).m(1, 1), 0);  // ideal depolarizer
  EXPECT_EQ(brdf(m, kDown45, -kUp), 0);                // transmission
  // Either side of the surface reflects.
  EXPECT_DOUBLE_EQ(brdf(m, -kDown45, -kUp), 0.7 / kPi);
}

TEST(Material, MixBrdfIsTheDiffuseShareOfEq21) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  EXPECT_TRUE(m.has_delta());
  EXPECT_DOUBLE_EQ(brdf(m, kDown45, kUp), 0.4 * 0.5 / kPi);
  EXPECT_FALSE(Material::fresnel(1.5).has_nondelta());
  EXPECT_EQ(brdf(Material::fresnel(1.5), kDown45, kUp), 0);
}

TEST(Material, SpecularLobeIsFresnelOrAConstantMirror) {
  const Material glass = Material::fresnel(1.5);
  testing::expect_mueller_near(specular(glass, 0.5).m, fresnel_mueller(1.5, 0.5), 1e-15);
  EXPECT_NEAR(specular(glass, 0.5).scalar, fresnel_amplitudes(1.5, 0.5).unpolarized(), 1e-15);
  const Material chrome = Material::mirror(0.5);
  for (double c : {0.05, 0.5, 1.0}) {
    testing::expect_mueller_near(specular(chrome, c).m, 0.5 * Mueller::diagonal(1, 1, -1, -1), 0);
    EXPECT_EQ(specular(chrome, c).scalar, 0.5);
  }
  EXPECT_EQ(specular(Material::lambert(0.5), 0.5).scalar, 0);
}

TEST(Material, SpecularSampleIsTheMirrorDirectionWithTheLobeOwnWeight) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  const BxdfSample s = sample(m, kDown45, 0.1, 0.3, 0.3);
  ASSERT_TRUE(s.valid);
  EXPECT_TRUE(s.delta());
  EXPECT_NEAR(s.direction.x, kDown45.x, 1e-15);
  EXPECT_NEAR(s.direction.z, -kDown45.z, 1e-15);
  // Not a * M_F: the probability a of choosing the lobe cancels (docs/physics.md, the mixture).
  testing::expect_mueller_near(s.weight, fresnel_mueller(1.5, std::sqrt(0.5)), 1e-15);
  EXPECT_DOUBLE_EQ(s.scalar_weight, s.weight(0, 0));
}

TEST(Material, DiffuseSampleLeavesOnTheLitSideWithWeightRho) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  Rng rng(8, 0);
  for (int i = 0; i < 1000; ++i) {
    const BxdfSample s =
        sample(m, kDown45, 0.6 + 0.4 * rng.uniform(), rng.uniform(), rng.uniform());
    ASSERT_TRUE(s.valid);
    EXPECT_FALSE(s.delta());
    EXPECT_GE(s.direction.z, 0);
    EXPECT_EQ(s.scalar_weight, 0.5);
    // From below the plane the light leaves downwards.
    const BxdfSample b = sample(m, -kDown45, 0.9, rng.uniform(), rng.uniform());
    EXPECT_LE(b.direction.z, 0);
  }
}

TEST(Material, LobeChoiceFrequencyIsTheSpecularFraction) {
  const Material m = Material::mix(0.3, 1.5, 0.5);
  Rng rng(9, 0);
  const int n = 100000;
  int delta = 0;
  for (int i = 0; i < n; ++i)
    delta += sample(m, kDown45, rng.uniform(), rng.uniform(), rng.uniform()).delta();
  EXPECT_NEAR(delta / double(n), 0.3, 5 * std::sqrt(0.3 * 0.7 / n));
}

TEST(Material, MeanSampledWeightIsTheAlbedoOfEq21ExactlyLinearInA) {
  // One bounce: E[weight] = a R_F(theta) + (1 - a) rho_D. A delta probability mixed into
  // the diffuse density (docs/physics.md, the mixture) would break this linearity.
  const double rF = fresnel_amplitudes(1.5, std::sqrt(0.5)).unpolarized();
  for (double a : {0.0, 0.25, 0.6, 1.0}) {
    const Material m = Material::mix(a, 1.5, 0.5);
    Rng rng(10, 0);
    const int n = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double w =
          sample(m, kDown45, rng.uniform(), rng.uniform(), rng.uniform()).scalar_weight;
      sum += w;
      sum2 += w * w;
    }
    const double mean = sum / n;
    const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, a * rF + (1 - a) * 0.5, 4 * se + 1e-12) << "a = " << a;
  }
}

TEST(Material, BlackLambertEndsTheHistory) {
  EXPECT_FALSE(sample(Material::lambert(0), kDown45, 0.5, 0.5, 0.5).valid);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

TEST(Mixture, IsTheWeightedSumOfEq21) {
  const Mueller f = fresnel_mueller(1.5, 0.6), d = depolarizer(0.5);
  const Mueller m = mixture(0.3, f, d);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_DOUBLE_EQ(m(i, j), 0.3 * f(i, j) + 0.7 * d(i, j));
  testing::expect_mueller_near(mixture(1, f, d), f, 0);
  testing::expect_mueller_near(mixture(0, f, d), d, 0);
}

}  // namespace
}  // namespace stokeslux
