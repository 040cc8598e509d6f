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

TEST(Material, LambertBrdfIsRhoOverPiForReflectionOnly) {
  const Material m = Material::lambert(0.7);
  EXPECT_FALSE(m.has_delta());
  EXPECT_TRUE(m.has_diffuse());
  EXPECT_DOUBLE_EQ(m.diffuse_brdf_scalar(kDown45, kUp, kUp), 0.7 / kPi);
  EXPECT_DOUBLE_EQ(m.diffuse_brdf(kDown45, kUp, kUp)(0, 0), 0.7 / kPi);
  EXPECT_EQ(m.diffuse_brdf(kDown45, kUp, kUp)(1, 1), 0);    // ideal depolarizer
  EXPECT_EQ(m.diffuse_brdf_scalar(kDown45, -kUp, kUp), 0);  // transmission
  // Either side of the surface reflects.
  EXPECT_DOUBLE_EQ(m.diffuse_brdf_scalar(-kDown45, -kUp, kUp), 0.7 / kPi);
}

TEST(Material, MixBrdfIsTheDiffuseShareOfEq21) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  EXPECT_TRUE(m.has_delta());
  EXPECT_DOUBLE_EQ(m.diffuse_brdf_scalar(kDown45, kUp, kUp), 0.4 * 0.5 / kPi);
  EXPECT_FALSE(Material::fresnel(1.5).has_diffuse());
  EXPECT_EQ(Material::fresnel(1.5).diffuse_brdf_scalar(kDown45, kUp, kUp), 0);
}

TEST(Material, SpecularLobeIsFresnelOrAConstantMirror) {
  const Material glass = Material::fresnel(1.5);
  testing::expect_mueller_near(glass.specular_mueller(0.5), fresnel_mueller(1.5, 0.5), 0);
  EXPECT_DOUBLE_EQ(glass.specular_scalar(-0.5), fresnel_amplitudes(1.5, 0.5).unpolarized());
  const Material chrome = Material::mirror(0.5);
  for (double c : {0.05, 0.5, 1.0}) {
    testing::expect_mueller_near(chrome.specular_mueller(c), 0.5 * Mueller::diagonal(1, 1, -1, -1),
                                 0);
    EXPECT_EQ(chrome.specular_scalar(c), 0.5);
  }
  EXPECT_EQ(Material::lambert(0.5).specular_scalar(0.5), 0);
}

TEST(Material, SpecularSampleIsTheMirrorDirectionWithTheLobeOwnWeight) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  const MaterialSample s = m.sample(kDown45, kUp, 0.1, 0.3, 0.3);
  ASSERT_TRUE(s.valid);
  EXPECT_TRUE(s.delta);
  EXPECT_NEAR(s.direction.x, kDown45.x, 1e-15);
  EXPECT_NEAR(s.direction.z, -kDown45.z, 1e-15);
  // Not a * M_F: the probability a of choosing the lobe cancels (MODEL.md section 5 note 3).
  testing::expect_mueller_near(s.weight, fresnel_mueller(1.5, std::sqrt(0.5)), 1e-15);
  EXPECT_DOUBLE_EQ(s.scalar_weight, s.weight(0, 0));
}

TEST(Material, DiffuseSampleLeavesOnTheLitSideWithWeightRho) {
  const Material m = Material::mix(0.6, 1.5, 0.5);
  Rng rng(8, 0);
  for (int i = 0; i < 1000; ++i) {
    const MaterialSample s =
        m.sample(kDown45, kUp, 0.6 + 0.4 * rng.uniform(), rng.uniform(), rng.uniform());
    ASSERT_TRUE(s.valid);
    EXPECT_FALSE(s.delta);
    EXPECT_GE(s.direction.z, 0);
    EXPECT_EQ(s.scalar_weight, 0.5);
    // From below the plane the light leaves downwards.
    const MaterialSample b = m.sample(-kDown45, kUp, 0.9, rng.uniform(), rng.uniform());
    EXPECT_LE(b.direction.z, 0);
  }
}

TEST(Material, LobeChoiceFrequencyIsTheSpecularFraction) {
  const Material m = Material::mix(0.3, 1.5, 0.5);
  Rng rng(9, 0);
  const int n = 100000;
  int delta = 0;
  for (int i = 0; i < n; ++i)
    delta += m.sample(kDown45, kUp, rng.uniform(), rng.uniform(), rng.uniform()).delta;
  EXPECT_NEAR(delta / double(n), 0.3, 5 * std::sqrt(0.3 * 0.7 / n));
}

TEST(Material, MeanSampledWeightIsTheAlbedoOfEq21ExactlyLinearInA) {
  // One bounce: E[weight] = a R_F(theta) + (1 - a) rho_D. A delta probability mixed into
  // the diffuse density (MODEL.md section 5 note 3) would break this linearity.
  const double rF = fresnel_amplitudes(1.5, std::sqrt(0.5)).unpolarized();
  for (double a : {0.0, 0.25, 0.6, 1.0}) {
    const Material m = Material::mix(a, 1.5, 0.5);
    Rng rng(10, 0);
    const int n = 100000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double w =
          m.sample(kDown45, kUp, rng.uniform(), rng.uniform(), rng.uniform()).scalar_weight;
      sum += w;
      sum2 += w * w;
    }
    const double mean = sum / n;
    const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, a * rF + (1 - a) * 0.5, 4 * se + 1e-12) << "a = " << a;
  }
}

TEST(Material, BlackLambertEndsTheHistory) {
  EXPECT_FALSE(Material::lambert(0).sample(kDown45, kUp, 0.5, 0.5, 0.5).valid);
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
