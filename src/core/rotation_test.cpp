#include "core/rotation.h"

#include <gtest/gtest.h>

namespace stokeslux {
namespace {

TEST(Rotation, QuarterTurnsAboutEachAxis) {
  const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  const Vec3 a = Rotation::about_axis(2, 90) * x;  // x -> y about z
  EXPECT_NEAR(a.y, 1, 1e-15);
  const Vec3 b = Rotation::about_axis(0, 90) * y;  // y -> z about x
  EXPECT_NEAR(b.z, 1, 1e-15);
  const Vec3 c = Rotation::about_axis(1, 90) * z;  // z -> x about y
  EXPECT_NEAR(c.x, 1, 1e-15);
}

TEST(Rotation, XThenYThenZ) {
  // x by 90 takes y to z; then y by 90 takes z to x; then z by 90 takes x to y.
  const Vec3 v = Rotation::from_degrees({90, 90, 90}) * Vec3{0, 1, 0};
  EXPECT_NEAR(v.x, 0, 1e-15);
  EXPECT_NEAR(v.y, 1, 1e-15);
  EXPECT_NEAR(v.z, 0, 1e-15);
}

}  // namespace
}  // namespace stokeslux
