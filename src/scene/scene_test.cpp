#include "scene/scene.h"

#include <gtest/gtest.h>

namespace stokeslux {
namespace {

Scene two_plates() {
  Scene s;
  s.materials.push_back(Material::lambert(0.5));
  s.primitives.push_back(make_rect({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, true));
  s.primitives.push_back(make_rect({0, 0, 1}, {0.1, 0, 0}, {0, 0.1, 0}, 0, true));
  return s;
}

TEST(Scene, NearestHitSkipsThePlaneTheRayLeaves) {
  const Scene s = two_plates();
  const Hit h = s.intersect({{0, 0, 2}, {0, 0, -1}}, -1);
  EXPECT_EQ(h.primitive, 1);
  const Hit below = s.intersect({{0, 0, 1}, {0, 0, -1}}, 1);
  EXPECT_EQ(below.primitive, 0);
  EXPECT_FALSE(s.intersect({{0, 0, 2}, {0, 0, 1}}, -1).found());
}

TEST(Scene, OcclusionStopsShortOfTheTarget) {
  const Scene s = two_plates();
  EXPECT_TRUE(s.occluded({0, 0, 2}, {0, 0, 0}, -1));           // the small plate is in between
  EXPECT_FALSE(s.occluded({0.5, 0.5, 2}, {0.5, 0.5, 0}, -1));  // beside it; ends on the floor
  EXPECT_FALSE(s.occluded({0, 0, 1}, {0.3, 0, 0}, 1));         // from the plate itself
}

TEST(Scene, LightsArePickedInProportionToFlux) {
  Scene s;
  s.lights.push_back(Light::disc({0, 0, 0}, {0, 0, 1}, 0.1, 100));
  s.lights.push_back(Light::disc({0, 0, 0}, {0, 0, 1}, 0.1, 300));
  EXPECT_EQ(s.total_flux(), 400);
  EXPECT_EQ(s.pick_light(0.2), 0);
  EXPECT_EQ(s.pick_light(0.3), 1);
  EXPECT_EQ(s.pick_light(0.99), 1);
}

TEST(DiscLight, RadianceAndEmission) {
  const Light l = Light::disc({0.5, 0.5, 0.9999}, {0, 0, -1}, 0.05, 1000);
  EXPECT_NEAR(l.radiance(), 40528.47, 0.01);  // MODEL.md section 6
  EXPECT_NEAR(l.emission_kernel({0, 0, -1}), 1 / std::numbers::pi, 1e-15);
  EXPECT_EQ(l.emission_kernel({0, 0, 1}), 0);
  const Vec3 p = l.sample_point(0.7, 0.2);
  EXPECT_NEAR(p.z, 0.9999, 1e-15);
  EXPECT_LE(std::hypot(p.x - 0.5, p.y - 0.5), 0.05);
}

}  // namespace
}  // namespace stokeslux
