#include "scene/scene.h"

#include <cmath>
#include <numbers>

#include "core/rng.h"
#include "scene/glare.h"
#include "scene/photometry.h"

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
  EXPECT_NEAR(l.radiance(), 40528.47, 0.01);  // the paper room's disc (README)
  EXPECT_NEAR(l.emission_kernel({0, 0, -1}), 1 / std::numbers::pi, 1e-15);
  EXPECT_EQ(l.emission_kernel({0, 0, 1}), 0);
  const Vec3 p = l.sample_point(0.7, 0.2);
  EXPECT_NEAR(p.z, 0.9999, 1e-15);
  EXPECT_LE(std::hypot(p.x - 0.5, p.y - 0.5), 0.05);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

TEST(Glare, GuthsIndexIsOneOnTheLineOfSightAndGrowsAwayFromIt) {
  EXPECT_DOUBLE_EQ(guth_position_index(0, 0), 1);
  EXPECT_DOUBLE_EQ(guth_position_index(0, 60), 1);
  // Further from the line of sight, and more to the side than above, glares less.
  EXPECT_LT(guth_position_index(20, 0), guth_position_index(40, 0));
  EXPECT_GT(guth_position_index(40, 0), guth_position_index(40, 80));
  // The fit at sigma = 30, tau = 45, by hand: ln p = 0.02223 * 30 + 0.0003290 * 900.
  const double a = (35.2 - 0.31889 * 45 - 1.22 * std::exp(-10.0)) * 1e-3;
  const double b = (21 + 0.26667 * 45 - 0.002963 * 45 * 45) * 1e-5;
  EXPECT_NEAR(guth_position_index(30, 45), std::exp(30 * a + 900 * b), 1e-12);
}

TEST(Glare, ViewAnglesMeasureFromTheLineOfSightAndTheVertical) {
  double sigma, tau;
  const Vec3 view{0, 1, 0}, up{0, 0, 1};
  view_angles(normalize(Vec3{0, 1, 1}), view, up, sigma, tau);  // straight above the line
  EXPECT_NEAR(sigma, 45, 1e-12);
  EXPECT_NEAR(tau, 0, 1e-6);
  view_angles(normalize(Vec3{1, 1, 0}), view, up, sigma, tau);  // beside it, level
  EXPECT_NEAR(sigma, 45, 1e-12);
  EXPECT_NEAR(tau, 90, 1e-12);
  double s2, t2;  // below the line of sight: the mirror image's angles
  view_angles(normalize(Vec3{1, 2, -1}), view, up, sigma, tau);
  view_angles(normalize(Vec3{1, 2, 1}), view, up, s2, t2);
  EXPECT_NEAR(sigma, s2, 1e-12);
  EXPECT_NEAR(tau, t2, 1e-12);
  EXPECT_NEAR(tau, 45, 1e-12);
  // An up that is not square to the view is made so.
  view_angles(normalize(Vec3{0, 1, 1}), view, normalize(Vec3{0, 1, 1}), sigma, tau);
  EXPECT_NEAR(tau, 0, 1e-6);
}

TEST(Glare, AnOpeningsProjectedAreaIsItsBottomAndSidesSeenFromTheDirection) {
  const LuminousOpening rect{0.2, 0.6, 0.05, false};  // 0.6 along x, 0.2 along y
  EXPECT_NEAR(rect.projected_area({0, 0, -1}), 0.12, 1e-15);
  EXPECT_NEAR(rect.projected_area({1, 0, 0}), 0.2 * 0.05, 1e-15);
  EXPECT_NEAR(rect.projected_area({0, 1, 0}), 0.6 * 0.05, 1e-15);
  const LuminousOpening disc{0.2, 0, 0, true};
  const double c = std::cos(0.5);
  EXPECT_NEAR(disc.projected_area({std::sin(0.5), 0, -c}), std::numbers::pi * 0.01 * c, 1e-15);
  EXPECT_TRUE((LuminousOpening{}).empty());
  EXPECT_FALSE(disc.empty());
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

TEST(Camera, PerspectiveAndFisheyeRaysAndThePixelFrame) {
  Camera c;
  c.position = {0, 0, 0};
  ASSERT_TRUE(c.aim({0, 5, 0}, {0, 0, 1}));
  c.width = 200;
  c.height = 100;
  c.fov = 90;
  Vec3 d;
  ASSERT_TRUE(c.ray(100, 50, d));  // the centre: the view direction
  EXPECT_NEAR(d.y, 1, 1e-15);
  ASSERT_TRUE(c.ray(200, 50, d));  // the right edge: half the fov to the right
  EXPECT_NEAR(std::atan2(d.x, d.y), std::numbers::pi / 4, 1e-12);
  ASSERT_TRUE(c.ray(100, 0, d));  // the top edge: up, square pixels
  EXPECT_NEAR(d.z / d.y, 0.5, 1e-12);
  // The pixel frame: reference axis the image's right, y the image's up, the light
  // travelling towards the camera.
  const Frame f = c.pixel_frame({0, 1, 0});
  EXPECT_NEAR(f.ref.x, 1, 1e-15);
  EXPECT_NEAR(f.y().z, 1, 1e-15);
  EXPECT_NEAR(f.dir.y, -1, 1e-15);
  c.projection = Camera::Projection::fisheye;
  ASSERT_TRUE(c.ray(150, 50, d));  // the circle's rim (radius 50): 90 degrees, to the right
  EXPECT_NEAR(d.x, 1, 1e-12);
  ASSERT_TRUE(c.ray(100, 25, d));  // halfway up: 45 degrees
  EXPECT_NEAR(std::atan2(d.z, d.y), std::numbers::pi / 4, 1e-12);
  EXPECT_FALSE(c.ray(160, 50, d));  // outside the circle
  // At the rim, where the ray runs along the right, the frame is still square to it.
  const Frame rim = c.pixel_frame({1, 0, 0});
  EXPECT_NEAR(dot(rim.ref, rim.dir), 0, 1e-15);
  EXPECT_NEAR(rim.y().z, 1, 1e-12);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// A spot that falls from 1000 cd at the nadir to 0 at 2.5 degrees: the 1-degree cell
// [2, 3) has a dark centre but emits in its first half. Forward sampling must deliver the
// emission kernel's whole integral (it missed a tenth of it when cells were sampled by
// their centres).
TEST(Photometry, ForwardSamplingDeliversTheKernelsIntegralAtASharpCutOff) {
  const Photometry p({0}, {0, 2.5, 180}, {{1000, 0, 0}});
  // The kernel's integral, intensity / flux over the sphere, finely (C-symmetric).
  double integral = 0;
  const int steps = 200000;
  for (int i = 0; i < steps; ++i) {
    const double g = (i + 0.5) / steps * std::numbers::pi;
    integral += p.intensity(0, g * 180 / std::numbers::pi) * 2 * std::numbers::pi * std::sin(g) *
                (std::numbers::pi / steps);
  }
  integral /= p.flux();
  Rng rng(3, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const auto [u1, u2] = draw2(rng);
    double w = 0;
    p.sample(u1, u2, w);
    sum += w;
    sum2 += w * w;
  }
  const double mean = sum / n, err = std::sqrt((sum2 / n - mean * mean) / (n - 1));
  EXPECT_NEAR(mean, integral, 4 * err + 1e-9);
  EXPECT_LT(err, 0.01 * integral);  // sharp enough to see a tenth missing
}

// Light selection by binary search of the running sums: over 1,000 lights of fluxes that
// span three decades, 2 million picks follow the pmf flux / total (chi-square, 999 degrees
// of freedom: mean 999, standard deviation 45; a fixed seed), and pick what the scan
// light by light picks; area lights alone likewise, with their densities.
TEST(Scene, LightSelectionFollowsTheFluxesOverAThousandLights) {
  Scene scene;
  Rng rng(11, 0);
  for (int i = 0; i < 1000; ++i) {
    const double flux = std::pow(10.0, 3 * rng.uniform());
    if (i % 3 == 0)
      scene.lights.push_back(Light::disc({i * 0.01, 0, 2}, {0, 0, -1}, 0.05, flux));
    else
      scene.lights.push_back(Light::point({i * 0.01, 0, 2}, flux));
  }
  scene.build();
  double total = 0, area = 0;
  for (const Light& l : scene.lights) {
    total += l.flux;
    if (l.has_area()) area += l.flux;
  }
  EXPECT_EQ(scene.total_flux(), total);  // the same sum, in the same order
  EXPECT_EQ(scene.area_flux(), area);
  std::vector<double> counts(scene.lights.size(), 0);
  constexpr int kPicks = 2'000'000;
  for (int k = 0; k < kPicks; ++k)
    counts[scene.pick_light(rng.uniform())] += 1;
  double chi2 = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double expected = kPicks * scene.lights[i].flux / total;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  EXPECT_LT(chi2, 999 + 6 * 44.7);
  EXPECT_GT(chi2, 999 - 6 * 44.7);
  // The scan light by light (lights added since build() are taken so) picks the same.
  Scene scanned = scene;
  scanned.light_sums.clear();
  int differ = 0;
  for (int k = 0; k < 100000; ++k) {
    const double u = rng.uniform();
    differ += scene.pick_light(u) != scanned.pick_light(u);
    const double a = rng.uniform(), b = rng.uniform(), c = rng.uniform();
    const LightPoint p = scene.sample_area_light_point(a, b, c);
    const LightPoint q = scanned.sample_area_light_point(a, b, c);
    differ += p.light != q.light || p.pdf_area != q.pdf_area;
    ASSERT_TRUE(scene.lights[p.light].has_area());
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(scene.pick_light(0.0), 0);
  EXPECT_EQ(scene.pick_light(std::nextafter(1.0, 0.0)), 999);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// A room of rects whose walls bound the scene's box, a pillar inside, and then the same
// room as a box with a ground around it (its walls no longer bound the scene's box, the
// box's own shortcut still applies): segments inside are blocked by the pillar only,
// segments through a wall by the wall.
TEST(Scene, ShadowRaysInARoomMeetOnlyWhatCanBlockThem) {
  for (bool ground : {false, true}) {
    Scene s;
    s.materials.push_back(Material::lambert(0.5));
    if (ground) {
      add_box(s, {0, 0, 0}, {4, 3, 3}, 0, true);
      s.primitives.push_back(make_rect({2, 1.5, 0}, {10, 0, 0}, {0, 10, 0}, 0, true));
    } else {
      add_box(s, {0, 0, 0}, {4, 3, 3}, 0, true);
      s.boxes.clear();  // six rects, no box shortcut
    }
    s.primitives.push_back(make_rect({2, 1.5, 1.5}, {0, 0.2, 0}, {0, 0, 1.5}, 0, true));  // pillar
    s.detectors.push_back(PointDetector{});
    s.detectors.back().position = {1, 1.5, 0.8};
    s.build();
    const std::string what = ground ? "box and ground" : "rects";
    ASSERT_EQ(s.bounds_scene.size(), s.primitives.size()) << what;
    EXPECT_EQ(s.bounds_scene[0] != 0, !ground) << what;  // the wall x = 0
    EXPECT_FALSE(s.bounds_scene.back()) << what;         // the pillar
    EXPECT_FALSE(s.occluded({1, 0.5, 0.8}, {1, 2.5, 2.9}, -1)) << what;
    EXPECT_TRUE(s.occluded({1, 1.5, 0.8}, {3, 1.5, 0.8}, -1)) << what;   // the pillar
    EXPECT_TRUE(s.occluded({1, 1.5, 0.8}, {-1, 1.5, 0.8}, -1)) << what;  // the wall x = 0
    EXPECT_FALSE(s.occluded({0, 1.5, 0.8}, {1, 1.5, 0.8}, 0)) << what;   // from the wall
  }
}

}  // namespace
}  // namespace stokeslux
