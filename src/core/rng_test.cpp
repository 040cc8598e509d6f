#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stokeslux {
namespace {

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
  Rng a(42, 17), b(42, 17);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, NeighbouringStreamsDiffer) {
  Rng a(42, 17), b(42, 18), c(43, 17);
  const auto x = a.next_u64();
  EXPECT_NE(x, b.next_u64());
  EXPECT_NE(x, c.next_u64());
}

TEST(Rng, UniformIsInTheUnitIntervalWithTheRightMoments) {
  Rng rng(1, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0);
    ASSERT_LT(u, 1);
    sum += u;
    sum2 += u * u;
  }
  // Mean 1/2 with standard error 1/sqrt(12 n); second moment 1/3 (s.e. ~0.3/sqrt(n)).
  EXPECT_NEAR(sum / n, 0.5, 5 * 0.2887 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0 / 3, 5 * 0.2982 / std::sqrt(n));
}

}  // namespace
}  // namespace stokeslux
