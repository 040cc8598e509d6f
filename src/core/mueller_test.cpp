#include "core/mueller.h"

#include <gtest/gtest.h>

#include <numbers>

namespace stokeslux {
namespace {

void expect_near(const Mueller& a, const Mueller& b, double tol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(a(i, j), b(i, j), tol) << "element " << i << j;
}

TEST(Mueller, ProductWithIdentityIsUnchanged) {
  Mueller m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      m(i, j) = i * 4 + j + 0.5;
  expect_near(m * Mueller::identity(), m, 0);
  expect_near(Mueller::identity() * m, m, 0);
}

TEST(Mueller, ProductIsRowByColumn) {
  Mueller a = Mueller::zero(), b = Mueller::zero();
  a(0, 1) = 2;
  b(1, 3) = 3;
  const Mueller c = a * b;
  EXPECT_EQ(c(0, 3), 6);
  EXPECT_EQ((b * a)(0, 3), 0);
}

TEST(Rotator, AnglesAdd) {
  const double angles[] = {0.0, 0.3, -1.1, 2.5, 4.0};
  for (double a : angles)
    for (double b : angles)
      expect_near(rotator(a) * rotator(b), rotator(a + b), 1e-14);
}

TEST(Rotator, HalfTurnIsIdentity) {
  expect_near(rotator(std::numbers::pi), Mueller::identity(), 1e-15);
}

TEST(Rotator, QuarterTurnFlipsLinearComponents) {
  expect_near(rotator(std::numbers::pi / 2), Mueller::diagonal(1, -1, -1, 1), 1e-15);
}

TEST(Rotator, KeepsIntensityAndCircularPart) {
  const StokesVector v{2, 0.3, -0.4, 0.5};
  const StokesVector r = rotator(0.77) * v;
  EXPECT_EQ(r[0], 2);
  EXPECT_EQ(r[3], 0.5);
  EXPECT_NEAR(r[1] * r[1] + r[2] * r[2], 0.25, 1e-15);
}

TEST(Depolarizer, KeepsOnlyScaledIntensity) {
  const StokesVector r = depolarizer(0.5) * StokesVector{1, 0.5, 0.5, 0.5};
  EXPECT_EQ(r, (StokesVector{0.5, 0, 0, 0}));
}

}  // namespace
}  // namespace stokeslux
