// Cameras (scene/camera.h, run/camera_render.h): Stokes images against analytic references,
// the camera frame's convention, polarizers in front of the lens, and reproducibility.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "run/camera_render.h"
#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

using testing::run;
constexpr double kPi = std::numbers::pi;

// The illuminance at distance h in front of a Lambertian disc of radiance L and radius a,
// at r from its axis, on a plane parallel to it.
double disc_illuminance(double L, double a, double h, double r) {
  const double s = h * h + r * r;
  return kPi * L / 2 * (1 - (s - a * a) / std::sqrt((s + a * a) * (s + a * a) - 4 * r * r * a * a));
}

// A grey wall at y = 2 facing -y, lit by a disc of radius 0.2 at y = 1 facing it; nothing
// else. The camera, beside the disc, looks at the wall off the disc's axis.
const char* kWall = R"(
materials: {grey: {type: lambert, reflectance: 0.5}}
surfaces: [{type: rect, center: [0, 2, 0], u: [1, 0, 0], v: [0, 0, 1], material: grey}]
lights: [{type: disc, center: [0, 1, 0], normal: [0, 1, 0], radius: 0.2, flux: 1000}]
detectors:
  - {type: camera, name: view, position: [0.6, 1, 0], look_at: [0.6, 2, 0.1], fov: 30,
     width: 12, height: 8, samples: 400}
  - {name: wall, position: [0.6, 1.999, 0], normal: [0, -1, 0]}
simulation: {histories: 20000, seed: 11, polarization: both, estimator: complete}
)";

// The wall's luminance rho E / pi at pixel (x, y), averaged over its footprint (8 x 8).
double wall_luminance(const Camera& cam, int x, int y) {
  const double L = 1000 / (kPi * kPi * 0.04), rho = 0.5;
  double expected = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      Vec3 d;
      EXPECT_TRUE(cam.ray(x + (i + 0.5) / 8, y + (j + 0.5) / 8, d));
      const Vec3 p = cam.position + ((2 - cam.position.y) / d.y) * d;
      expected += rho / kPi * disc_illuminance(L, 0.2, 1, std::hypot(p.x, p.z)) / 64;
    }
  return expected;
}

void expect_the_walls_luminance(const std::vector<Override>& o) {
  const SceneFile f = load_scene_text(kWall, "wall.yaml", o);
  ASSERT_EQ(f.scene.cameras.size(), 1u);
  const RunResult r = run(f);
  ASSERT_EQ(r.cameras.size(), 1u);
  const CameraResult& img = r.cameras[0];
  const Camera& cam = f.scene.cameras[0];
  const double L = 1000 / (kPi * kPi * 0.04);
  int checked = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double expected = wall_luminance(cam, x, y);
      const std::size_t k = static_cast<std::size_t>(y) * img.width + x;
      const Estimate& s0 = img.stokes[0][k];
      EXPECT_NEAR(s0.mean, expected, 4 * s0.err + 1e-3 * expected) << x << " " << y;
      EXPECT_LT(s0.err, 0.05 * expected);
      EXPECT_NEAR(img.scalar[k].mean, expected, 4 * img.scalar[k].err + 1e-3 * expected);
      // A Lambertian reflection depolarizes: no S1, S2, S3 at all.
      for (int c = 1; c < 4; ++c)
        EXPECT_EQ(img.stokes[c][k].mean, 0) << c;
      ++checked;
    }
  EXPECT_EQ(checked, 96);
  // The point detector on the wall in the same run: L = rho E / pi near its pixel.
  const DetectorResult& wall = r.detectors[0];
  const double e = disc_illuminance(L, 0.2, 1, 0.6);
  EXPECT_NEAR(wall.pol.mean, e, 4 * wall.pol.err + 1e-3 * e);
}

TEST(Camera, ALambertianWallLitByADiscHasLuminanceRhoEOverPiAndNoPolarization) {
  expect_the_walls_luminance({});
}

// sampler: rqmc: each pixel's 400 samples are 8 randomizations of 50 scrambled Sobol'
// points, its error their means' scatter; the same analytic image.
TEST(Camera, ByRqmcTheWallHasTheSameLuminance) {
  expect_the_walls_luminance({{"simulation.sampler", "rqmc"}});
}

// The pixels' errors by RQMC against the scatter of 30 renders of other seeds: the mean
// square error reported over the 96 pixels' mean square deviation (measured 0.99), within
// bounds the scatter's uncertainty (26 % per pixel) keeps far; and smaller than
// independent samples give (a pixel's place and the point on the disc are the points'
// first two pairs).
TEST(Camera, ByRqmcPixelErrorsMatchTheScatterOfRendersAndAreSmaller) {
  constexpr int kSeeds = 30;
  double reported = 0, scatter = 0, plain = 0;
  std::vector<double> sum(96), sum2(96);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const SceneFile f = load_scene_text(
        testing::replaced(kWall, "samples: 400", "samples: 64"), "wall.yaml",
        {{"simulation.sampler", "rqmc"}, {"simulation.seed", std::to_string(seed)}});
    const CameraResult img = *render_camera(f.scene, 0, f.settings, 2);
    for (std::size_t k = 0; k < 96; ++k) {
      const Estimate& s0 = img.stokes[0][k];
      sum[k] += s0.mean;
      sum2[k] += s0.mean * s0.mean;
      reported += s0.err * s0.err / kSeeds;
    }
    if (seed == 1) {
      const SceneFile g =
          load_scene_text(testing::replaced(kWall, "samples: 400", "samples: 64"), "wall.yaml");
      const CameraResult ind = *render_camera(g.scene, 0, g.settings, 2);
      for (std::size_t k = 0; k < 96; ++k)
        plain += ind.stokes[0][k].err * ind.stokes[0][k].err;
    }
  }
  for (std::size_t k = 0; k < 96; ++k) {
    const double m = sum[k] / kSeeds;
    scatter += (sum2[k] / kSeeds - m * m) * kSeeds / (kSeeds - 1);
  }
  EXPECT_GT(reported / scatter, 0.5);
  EXPECT_LT(reported / scatter, 2.0);
  EXPECT_LT(reported, 0.5 * plain);  // measured: 8.2 times smaller (8 randomizations of 8)
}

// A point light's luminous opening (0.3 m along x, 0.2 m along y, 0.1 m of luminous
// sides) is seen with the luminance its intensity implies, I / A_proj(w), A_proj(w) =
// 0.06 |w_z| + 0.1 (0.2 |w_x| + 0.3 |w_y|) (the glare rating's): from below on its
// bottom, from the side on its side, and in a mirror times the mirror's reflectance. The
// views (0.02 degrees) are far narrower than the opening, so every sample of every pixel
// ends on it along nearly the central direction.
TEST(Camera, ALuminousOpeningIsSeenWithTheLuminanceItsIntensityImplies) {
  const double intensity = 1000 / (4 * kPi);
  const auto luminance = [&](const Vec3& w) {
    return intensity /
           (0.06 * std::fabs(w.z) + 0.1 * (0.2 * std::fabs(w.x) + 0.3 * std::fabs(w.y)));
  };
  const std::string scene = R"(
materials: {mirror: {type: mirror, reflectance: 0.5}}
surfaces: [{type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: mirror}]
lights:
  - {type: point, position: [1, 0, 1], flux: 1000,
     opening: {length: 0.3, width: 0.2, height: 0.1}}
detectors:
  - {type: camera, name: below, position: [1, 0, 0.2], look_at: [1, 0, 2], up: [0, 1, 0],
     fov: 0.02, width: 3, height: 3, samples: 4}
  - {type: camera, name: side, position: [4, 0, 1.05], look_at: [0, 0, 1.05], fov: 0.02,
     width: 3, height: 3, samples: 4}
  - {type: camera, name: mirror, position: [-1, 0, 1], look_at: [0, 0, 0], fov: 0.02,
     width: 3, height: 3, samples: 4}
simulation: {seed: 3, polarization: both, estimator: backward}
)";
  const SceneFile f = load_scene_text(scene, "opening.yaml");
  const RunResult r = run(f);
  ASSERT_EQ(r.cameras.size(), 3u);
  const double expected[3] = {luminance({0, 0, -1}), luminance({1, 0, 0}),
                              0.5 * luminance({-std::sqrt(0.5), 0, -std::sqrt(0.5)})};
  for (int c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < r.cameras[c].stokes[0].size(); ++k) {
      EXPECT_NEAR(r.cameras[c].stokes[0][k].mean, expected[c], 1e-3 * expected[c])
          << r.cameras[c].name << " pixel " << k;
      EXPECT_NEAR(r.cameras[c].scalar[k].mean, expected[c], 1e-3 * expected[c]);
    }
  // Without an opening the light is a point no pixel sees.
  std::string without = scene;
  const std::string opening = ",\n     opening: {length: 0.3, width: 0.2, height: 0.1}";
  without.erase(without.find(opening), opening.size());
  const SceneFile bare = load_scene_text(without, "point.yaml");
  const RunResult dark = run(bare);
  EXPECT_EQ(dark.cameras[0].stokes[0][4].mean, 0);
}

// The Brewster scene: a glass plate (Fresnel reflection, n = 1.5) at z = 0, a small disc
// light and a camera on either side of its normal at Brewster's angle, the plane of
// incidence x-z vertical in the image. `extra`: more surfaces (a polarizer in front of
// the lens).
double brewster() {
  return std::atan(1.5);
}

std::string brewster_scene(const std::string& extra = "") {
  const double t = brewster(), d = 2;
  return fmt::format(R"(
materials:
  glass: {{type: fresnel, ior: 1.5}}
  film_h: {{type: polarizer, axis: [0, 1, 0]}}
  film_v: {{type: polarizer, axis: [{c}, 0, {s}]}}
  film_d: {{type: polarizer, axis: [{c}, -1, {s}]}}
surfaces:
  - {{type: rect, center: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], material: glass}}
{extra}lights:
  - {{type: disc, center: [{lx}, 0, {lz}], normal: [{nx}, 0, {nz}], radius: 0.03, flux: 100}}
detectors:
  - {{type: camera, name: brewster, position: [{cx}, 0, {cz}], look_at: [0, 0, 0], fov: 4,
     width: 9, height: 9, samples: 256}}
simulation: {{seed: 2, polarization: both, estimator: backward}}
)",
                     fmt::arg("c", std::cos(t)), fmt::arg("s", std::sin(t)),
                     fmt::arg("extra", extra), fmt::arg("lx", d * std::sin(t)),
                     fmt::arg("lz", d * std::cos(t)), fmt::arg("nx", -std::sin(t)),
                     fmt::arg("nz", -std::cos(t)), fmt::arg("cx", -d * std::sin(t)),
                     fmt::arg("cz", d * std::cos(t)));
}

// The brightest pixel of an image's S0.
std::size_t brightest(const CameraResult& c) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < c.stokes[0].size(); ++k)
    if (c.stokes[0][k].mean > c.stokes[0][best].mean) best = k;
  return best;
}

TEST(Camera, AReflectionAtBrewstersAngleIsLinearlyPolarizedAcrossThePlaneOfIncidence) {
  const RunResult r = run(load_scene_text(brewster_scene(), "brewster.yaml"));
  const CameraResult& c = r.cameras[0];
  const std::size_t k = brightest(c);
  const Estimate s0 = c.stokes[0][k], s1 = c.stokes[1][k], s2 = c.stokes[2][k];
  ASSERT_GT(s0.mean, 0);
  EXPECT_GT(s0.mean, 20 * s0.err);
  // DoLP 1: all of it in S1. The camera's right is the world's -y, across the plane of
  // incidence (x-z), which is where s-polarized light's field lies: S1 = +S0, AoLP 0.
  const double dolp = std::hypot(s1.mean, s2.mean) / s0.mean;
  EXPECT_NEAR(dolp, 1, 4 * s0.err / s0.mean + 1e-3);
  EXPECT_NEAR(s1.mean / s0.mean, 1, 4 * s0.err / s0.mean + 1e-3);
  const double aolp = 0.5 * std::atan2(s2.mean, s1.mean) * 180 / kPi;
  EXPECT_NEAR(aolp, 0, 0.5);
  EXPECT_NEAR(c.stokes[3][k].mean, 0, 1e-9 * s0.mean);
  // Polarization-blind transport sees the same reflectance, (R_s + R_p) / 2 either way.
  EXPECT_NEAR(c.scalar[k].mean, s0.mean, 4 * std::hypot(c.scalar[k].err, s0.err));
}

TEST(Camera, APolarizerInFrontOfTheLensPassesOrStopsTheBrewsterReflection) {
  const RunResult open = run(load_scene_text(brewster_scene(), "open.yaml"));
  const CameraResult& o = open.cameras[0];
  const std::size_t k = brightest(o);
  // A film square to the view, 0.3 m in front of the camera, its axis along the image's
  // horizontal (world y) or vertical (in the plane of incidence).
  const double t = brewster();
  const Vec3 cam{-2 * std::sin(t), 0, 2 * std::cos(t)}, f = normalize(-cam);
  const Vec3 at = cam + 0.3 * f, up = cross(Vec3{0, -1, 0}, f);
  const auto film = [&](const char* m) {
    return fmt::format(
        "  - {{type: rect, center: [{}, {}, {}], u: [0, 0.2, 0], v: [{}, {}, {}], material: {}}}\n",
        at.x, at.y, at.z, 0.2 * up.x, 0.2 * up.y, 0.2 * up.z, m);
  };
  const RunResult h = run(load_scene_text(brewster_scene(film("film_h")), "h.yaml"));
  const RunResult v = run(load_scene_text(brewster_scene(film("film_v")), "v.yaml"));
  const Estimate open_s0 = o.stokes[0][k], pass = h.cameras[0].stokes[0][k],
                 stop = v.cameras[0].stokes[0][k];
  EXPECT_NEAR(pass.mean, open_s0.mean, 4 * std::hypot(pass.err, open_s0.err));
  EXPECT_GT(pass.mean, 0.9 * open_s0.mean);
  EXPECT_LT(stop.mean, 1e-3 * open_s0.mean);
  // Behind the passing film the light is still polarized along the image's horizontal.
  EXPECT_NEAR(h.cameras[0].stokes[1][k].mean / pass.mean, 1, 1e-3);
  // A film at 45 degrees between the image's right and up (world -y and the in-plane
  // vertical) passes half, polarized along its axis: S2 = +S0 in the camera's frame.
  const RunResult d = run(load_scene_text(brewster_scene(film("film_d")), "d.yaml"));
  const Estimate half = d.cameras[0].stokes[0][k];
  EXPECT_NEAR(half.mean, 0.5 * open_s0.mean, 4 * std::hypot(half.err, 0.5 * open_s0.err));
  EXPECT_NEAR(d.cameras[0].stokes[2][k].mean / half.mean, 1, 1e-3);
  EXPECT_NEAR(d.cameras[0].stokes[1][k].mean / half.mean, 0, 1e-3);
}

void expect_the_same_image_at_one_and_two_threads(const std::vector<Override>& o) {
  const SceneFile f =
      load_scene_text(testing::replaced(kWall, "samples: 400", "samples: 16"), "wall.yaml", o);
  const CameraResult a = *render_camera(f.scene, 0, f.settings, 1);
  const CameraResult b = *render_camera(f.scene, 0, f.settings, 2);
  ASSERT_EQ(a.stokes[0].size(), b.stokes[0].size());
  for (std::size_t k = 0; k < a.stokes[0].size(); ++k) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(a.stokes[c][k].mean, b.stokes[c][k].mean) << k;
      EXPECT_EQ(a.stokes[c][k].err, b.stokes[c][k].err) << k;
    }
    EXPECT_EQ(a.scalar[k].mean, b.scalar[k].mean) << k;
  }
  EXPECT_EQ(a.counters.collisions, b.counters.collisions);
}

TEST(Camera, TheImageIsTheSameAtOneAndTwoThreads) {
  expect_the_same_image_at_one_and_two_threads({});
  expect_the_same_image_at_one_and_two_threads({{"simulation.sampler", "rqmc"}});
}

}  // namespace
}  // namespace stokeslux
