#include "scene/portals.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "core/rng.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;

Light uniform_sky() {
  SkySettings s;
  s.model = SkyModel::uniform;
  s.zenith_luminance = 1;
  return Light::sky_light(std::make_shared<const Sky>(s));
}

// The solid angle of the rectangle [0, a] x [0, b] at height h seen from below its corner.
double corner_solid_angle(double a, double b, double h) {
  return std::atan(a * b / (h * std::sqrt(a * a + b * b + h * h)));
}

// The mixture's samples from x, weighted by 1 / pdf, integrate any function of direction:
// here the indicator of the directions through the portals, their solid angle.
struct Integral {
  double mean = 0, err = 0;
};
Integral solid_angle_through(const PortalSet& set, const Vec3& x, std::uint64_t seed) {
  const Light sky = uniform_sky();
  Rng rng(seed, 0);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform(), u4 = rng.uniform();
    double table_pdf;
    const Vec3 table_w = sky.sample_incoming(u1, u2, table_pdf);
    double pdf;
    const Vec3 w = set.aim(sky, x, table_w, u1, u2, u3, u4, pdf);
    EXPECT_NEAR(pdf, set.pdf(sky, x, w), 1e-12 * pdf);
    double v = 0;
    for (const Portal& p : set.portals())
      if (p.crossing(x, w) > 0) v = 1 / pdf;
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n;
  return {mean, std::sqrt((sum2 / n - mean * mean) / (n - 1))};
}

TEST(Portals, AimedDirectionsWeighedByTheirDensityGiveTheSolidAngleOfARectangle) {
  // A 0.8 x 0.5 rectangle at height 1, seen from a point off its axis (the four corner
  // rectangles of the decomposition all lie on one side).
  PortalSet set;
  set.assign({Portal::of(make_rect({0, 0, 1}, {0.4, 0, 0}, {0, 0.25, 0}, -1, true))});
  const Vec3 x{0.1, -0.05, 0};
  const double expected = corner_solid_angle(0.5, 0.2, 1) + corner_solid_angle(0.5, 0.3, 1) +
                          corner_solid_angle(0.3, 0.2, 1) + corner_solid_angle(0.3, 0.3, 1);
  const Integral got = solid_angle_through(set, x, 1);
  EXPECT_NEAR(got.mean, expected, 4 * got.err);
  EXPECT_NEAR(got.mean, expected, 0.01 * expected);
  EXPECT_LT(got.err, 0.002 * expected);  // through the portal: hardly any noise
}

TEST(Portals, TwoTrianglesMakeTheRectangleAndADiscItsCone) {
  // The same rectangle as two triangles (a pair of portals sharing an edge).
  PortalSet triangles;
  const Vec3 a{-0.4, -0.25, 1}, b{0.4, -0.25, 1}, c{0.4, 0.25, 1}, d{-0.4, 0.25, 1};
  triangles.assign({Portal::triangle(a, b, c), Portal::triangle(a, c, d)});
  const double rect = 4 * corner_solid_angle(0.4, 0.25, 1);
  const Integral t = solid_angle_through(triangles, {0, 0, 0}, 2);
  EXPECT_NEAR(t.mean, rect, 4 * t.err);
  EXPECT_NEAR(t.mean, rect, 0.01 * rect);
  // A disc of radius 0.3 at height 1, seen on its axis: 2 pi (1 - cos of its half angle).
  PortalSet disc;
  disc.assign({Portal::of(make_disc({0, 0, 1}, {0, 0, -1}, 0.3, -1))});
  const double cone = 2 * kPi * (1 - 1 / std::sqrt(1 + 0.09));
  const Integral g = solid_angle_through(disc, {0, 0, 0}, 3);
  EXPECT_NEAR(g.mean, cone, 4 * g.err);
  EXPECT_NEAR(g.mean, cone, 0.01 * cone);
}

TEST(Portals, ADirectionThroughNoPortalKeepsTheSkysShare) {
  PortalSet set;
  set.assign({Portal::of(make_rect({0, 0, 1}, {0.4, 0, 0}, {0, 0.25, 0}, -1, true))});
  const Light sky = uniform_sky();
  const Vec3 w = normalize(Vec3{1, 0, 0.2});  // misses the portal, above the horizon
  EXPECT_NEAR(set.pdf(sky, {0, 0, 0}, w), (1 - kPortalFraction) * sky.pdf_incoming(w), 1e-15);
  EXPECT_EQ(set.pdf(sky, {0, 0, 0}, Vec3{0, 0, -1}), 0);  // below the horizon: nothing
}

TEST(Portals, LinesThroughAPortalKeepTheFluxAndWeighTheAreaItShows) {
  // Lines along d from the bounding disc or through the portal: their weights average 1
  // (the history's flux is kept), and those through the portal carry its share of the
  // disc, its area projected along d over pi R^2.
  Scene s;
  s.bound_center = {0, 0, 0.5};
  s.bound_radius = 2;
  s.portals.assign({Portal::of(make_rect({0, 0, 1}, {0.4, 0, 0}, {0, 0.25, 0}, -1, true))});
  const Vec3 d = normalize(Vec3{0.3, 0.2, -1});
  Rng rng(4, 0);
  const int n = 400000;
  double all = 0, through = 0, through2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform(), u4 = rng.uniform();
    double weight;
    const Vec3 p = s.infinite_start(d, u1, u2, u3, u4, weight);
    // Every line starts outside the sphere, on the disc's plane.
    ASSERT_NEAR(dot(p - s.bound_center, d), -s.bound_radius, 1e-9);
    all += weight;
    if (s.portals.crossings(p, d) > 0) {
      through += weight;
      through2 += weight * weight;
    }
  }
  EXPECT_NEAR(all / n, 1, 0.02);
  const double expected = 0.8 * 0.5 * std::fabs(d.z) / (kPi * 4);
  const double mean = through / n, err = std::sqrt((through2 / n - mean * mean) / (n - 1));
  EXPECT_NEAR(mean, expected, 4 * err);
  EXPECT_NEAR(mean, expected, 0.01 * expected);
}

TEST(Portals, ALineAlongEveryPortalsPlaneStartsOnTheDiscWithItsFlux) {
  // A vertical portal and a direction in its plane: it shows no area, so every line comes
  // from the disc, weighing 1 (not 0 / 0).
  Scene s;
  s.bound_center = {0, 0, 0.5};
  s.bound_radius = 2;
  s.portals.assign({Portal::of(make_rect({0, 0, 1}, {0.4, 0, 0}, {0, 0, 0.25}, -1, true))});
  const Vec3 d{1, 0, 0};
  ASSERT_EQ(s.portals.projected_area(d), 0);
  for (double u3 : {0.05, 0.95}) {
    double weight = -1;
    const Vec3 p = s.infinite_start(d, 0.3, 0.6, u3, 0.5, weight);
    EXPECT_EQ(weight, 1) << u3;
    EXPECT_NEAR(dot(p - s.bound_center, d), -s.bound_radius, 1e-9) << u3;
  }
}

TEST(Portals, TheScenesThinSheetsBecomePortalsUnlessTheySayNo) {
  Scene s;
  s.materials.push_back(Material::lambert(0.5));
  s.materials.push_back(Material::thin_dielectric(1.52, 0));
  s.primitives.push_back(make_rect({0, 0, 0}, {2, 0, 0}, {0, 2, 0}, 0, true));      // a floor
  s.primitives.push_back(make_rect({0, 0, 1}, {0.4, 0, 0}, {0, 0.2, 0}, 1, true));  // a pane
  s.primitives.push_back(make_rect({1, 0, 1}, {0.4, 0, 0}, {0, 0.2, 0}, 1, true));  // refused
  s.primitives.back().portal = 0;
  s.primitives.push_back(make_rect({-1, 0, 1}, {0.1, 0, 0}, {0, 0.1, 0}, 0, true));  // asked for
  s.primitives.back().portal = 1;
  s.openings.push_back(Portal::of(make_disc({0, 5, 1}, {0, 0, 1}, 0.5, -1)));  // a hole, far out
  s.build();
  EXPECT_TRUE(s.portals.empty());  // no light at infinity: no portals
  s.lights.push_back(uniform_sky());
  s.build();
  ASSERT_EQ(s.portals.portals().size(), 3u);
  EXPECT_NEAR(s.portals.portals()[0].area, kPi * 0.25, 1e-12);  // the opening
  EXPECT_NEAR(s.portals.portals()[1].area, 0.32, 1e-12);        // the pane
  EXPECT_NEAR(s.portals.portals()[2].area, 0.04, 1e-12);        // the floor's patch
  // The opening lies inside the bounding sphere (a line through it starts outside).
  EXPECT_GE(s.bound_radius, length(Vec3{0, 5, 1} - s.bound_center) + 0.5);
  EXPECT_TRUE(s.portals.serve_from(s.lights[0]));
  EXPECT_FALSE(s.portals.serve_from(Light::sun_light({0, 0, 1}, 1000, {0, 0, 1})));
}

TEST(Portals, MoreThanTheMostKeepsTheLargest) {
  std::vector<Portal> many;
  for (std::size_t i = 0; i < kMaxPortals + 10; ++i)
    many.push_back(Portal::of(make_disc({double(i), 0, 0}, {0, 0, 1}, 0.01 * double(i + 1), -1)));
  PortalSet set;
  set.assign(many);
  ASSERT_EQ(set.portals().size(), kMaxPortals);
  EXPECT_NEAR(set.portals().front().radius, 0.01 * double(kMaxPortals + 10), 1e-12);
  EXPECT_NEAR(set.portals().back().radius, 0.11, 1e-12);
}

}  // namespace
}  // namespace stokeslux
