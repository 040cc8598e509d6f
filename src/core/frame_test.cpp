#include "core/frame.h"

#include <gtest/gtest.h>

#include <numbers>

namespace stokeslux {
namespace {

TEST(Frame, IsRightHanded) {
  const Frame f{{0, 0, 1}, {1, 0, 0}};
  const Vec3 y = f.y();
  EXPECT_EQ(y.x, 0);
  EXPECT_EQ(y.y, 1);
  EXPECT_EQ(y.z, 0);
}

TEST(Frame, PerpendicularToProjectsTheHint) {
  const Vec3 d = normalize(Vec3{1, 1, 0});
  const Vec3 p = perpendicular_to(d, {1, 0, 0});
  EXPECT_NEAR(dot(p, d), 0, 1e-15);
  EXPECT_NEAR(length(p), 1, 1e-15);
  EXPECT_GT(p.x, 0);
}

TEST(Frame, PerpendicularToAParallelHintStillGivesAUnitPerpendicular) {
  const Vec3 d{0, 0, -1};
  const Vec3 p = perpendicular_to(d, {0, 0, 2});
  EXPECT_NEAR(dot(p, d), 0, 1e-15);
  EXPECT_NEAR(length(p), 1, 1e-15);
}

TEST(Frame, RotationAngleIsCounterClockwiseFromXTowardsY) {
  const Frame f{{0, 0, 1}, {1, 0, 0}};
  EXPECT_NEAR(rotation_angle(f, {0, 1, 0}), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(rotation_angle(f, {0, -1, 0}), -std::numbers::pi / 2, 1e-15);
}

TEST(OrthonormalBasis, IsOrthonormalAndRightHanded) {
  const Vec3 normals[] = {
      {0, 0, 1}, {0, 0, -1}, normalize(Vec3{1, 2, 3}), normalize(Vec3{-1, 0.1, -0.2})};
  for (const Vec3& n : normals) {
    Vec3 t, b;
    orthonormal_basis(n, t, b);
    EXPECT_NEAR(dot(t, b), 0, 1e-15);
    EXPECT_NEAR(dot(t, n), 0, 1e-15);
    EXPECT_NEAR(length(t), 1, 1e-15);
    const Vec3 c = cross(t, b);
    EXPECT_NEAR(dot(c, n), 1, 1e-15);
  }
}

}  // namespace
}  // namespace stokeslux
