#include "scene/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stokeslux {
namespace {

TEST(Rect, HitsInsideAndMissesOutsideItsExtents) {
  const Primitive r = make_rect({0, 0, 1}, {0.5, 0, 0}, {0, 0.25, 0}, 0, true);
  EXPECT_EQ(r.normal.z, 1);
  Hit h;
  ASSERT_TRUE(intersect(r, {{0.4, 0.2, 3}, {0, 0, -1}}, 1e-9, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 2);
  EXPECT_TRUE(h.front);
  Hit miss;
  EXPECT_FALSE(intersect(r, {{0.6, 0, 3}, {0, 0, -1}}, 1e-9, kInfinity, miss));
  EXPECT_FALSE(intersect(r, {{0, 0.3, 3}, {0, 0, -1}}, 1e-9, kInfinity, miss));
  EXPECT_FALSE(intersect(r, {{0, 0, 3}, {1, 0, 0}}, 1e-9, kInfinity, miss));  // parallel
  EXPECT_FALSE(intersect(r, {{0, 0, 3}, {0, 0, 1}}, 1e-9, kInfinity, miss));  // behind
  Hit back;
  ASSERT_TRUE(intersect(r, {{0, 0, 0}, {0, 0, 1}}, 1e-9, kInfinity, back));
  EXPECT_FALSE(back.front);
}

TEST(Disc, HitsWithinItsRadius) {
  const Primitive d = make_disc({1, 1, 1}, {0, 0, 2}, 0.5, 0);
  Hit h;
  EXPECT_TRUE(intersect(d, {{1.3, 1.3, 2}, {0, 0, -1}}, 1e-9, kInfinity, h));
  Hit m;
  EXPECT_FALSE(intersect(d, {{1.4, 1.4, 2}, {0, 0, -1}}, 1e-9, kInfinity, m));
}

TEST(Sphere, OutwardAndInwardNormals) {
  const Primitive out = make_sphere({0, 0, 0}, 2, false, 0);
  Hit h;
  ASSERT_TRUE(intersect(out, {{0, 0, 5}, {0, 0, -1}}, 1e-9, kInfinity, h));
  EXPECT_DOUBLE_EQ(h.t, 3);
  EXPECT_TRUE(h.front);
  EXPECT_DOUBLE_EQ(h.normal.z, 1);
  const Primitive in = make_sphere({0, 0, 0}, 2, true, 0);
  Hit hi;
  ASSERT_TRUE(intersect(in, {{0, 0, 0}, {1, 0, 0}}, 1e-9, kInfinity, hi));
  EXPECT_DOUBLE_EQ(hi.t, 2);
  EXPECT_TRUE(hi.front);
  EXPECT_DOUBLE_EQ(hi.normal.x, -1);
  // A ray leaving a point on the inside wall finds the far wall, not its own start.
  Hit chord;
  const Vec3 start{0, 0, -2};
  ASSERT_TRUE(intersect(in, {start, normalize(Vec3{0.6, 0, 0.8})}, 1e-9, kInfinity, chord));
  EXPECT_NEAR(length(chord.point), 2, 1e-12);
  EXPECT_GT(chord.t, 1);
}

TEST(Intersect, RespectsTheInterval) {
  const Primitive r = make_rect({0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0, true);
  Hit h;
  EXPECT_FALSE(intersect(r, {{0, 0, 3}, {0, 0, -1}}, 1e-9, 1.5, h));
  h.t = 1.0;  // something nearer was already found
  EXPECT_FALSE(intersect(r, {{0, 0, 3}, {0, 0, -1}}, 1e-9, kInfinity, h));
}

}  // namespace
}  // namespace stokeslux
