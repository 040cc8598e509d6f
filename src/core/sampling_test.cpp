#include "core/sampling.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace stokeslux {
namespace {

TEST(CosineHemisphere, StaysAboveTheSurfaceWithMeanCosineTwoThirds) {
  Rng rng(3, 0);
  const Vec3 n = normalize(Vec3{0.3, -0.4, 0.8});
  const int count = 200000;
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    const Vec3 d = sample_cosine_hemisphere(n, rng.uniform(), rng.uniform());
    ASSERT_NEAR(length(d), 1, 1e-12);
    const double c = dot(d, n);
    ASSERT_GE(c, 0);
    sum += c;
  }
  // E[cos] = 2/3 under pdf cos/pi; its standard deviation is sqrt(1/2 - 4/9) = 0.2357.
  EXPECT_NEAR(sum / count, 2.0 / 3, 5 * 0.2357 / std::sqrt(count));
}

TEST(UnitDisc, HasUniformAreaDensity) {
  Rng rng(4, 0);
  const int count = 200000;
  int inner = 0;
  for (int i = 0; i < count; ++i) {
    double x, y;
    sample_unit_disc(rng.uniform(), rng.uniform(), x, y);
    ASSERT_LE(x * x + y * y, 1 + 1e-12);
    if (x * x + y * y < 0.25) ++inner;
  }
  // A disc of half the radius holds a quarter of the area: binomial p = 1/4.
  EXPECT_NEAR(inner / double(count), 0.25, 5 * std::sqrt(0.25 * 0.75 / count));
}

}  // namespace
}  // namespace stokeslux
