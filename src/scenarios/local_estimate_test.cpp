// The local estimate against analytic answers (docs/physics.md, the local estimate).

#include "transport/local_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

constexpr double kPi = std::numbers::pi;

using testing::paper_room;
using testing::run;

using testing::disc_illuminance;

TEST(LocalEstimate, DirectLightMatchesTheDiscFormulaAtTheNinePaperRoomPoints) {
  const SceneFile f =
      paper_room({{"surfaces.0.material", "black"}, {"simulation.histories", "200000"}});
  const RunResult r = run(f);
  const double L = 1000 / (kPi * kPi * 0.05 * 0.05);
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    const Vec3 p = f.scene.detectors[i].position;
    const double expected = disc_illuminance(L, 0.05, 0.9999, std::hypot(p.x - 0.5, p.y - 0.5));
    const Estimate& e = r.detectors[i].pol;
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << f.scene.detectors[i].name;
    EXPECT_NEAR(e.mean, expected, 0.003 * expected) << f.scene.detectors[i].name;
    EXPECT_LT(e.err, 0.003 * expected);
    EXPECT_EQ(r.detectors[i].indirect.mean, 0);  // black walls reflect nothing
  }
  // The reference values of the paper room (the disc formula).
  EXPECT_NEAR(disc_illuminance(L, 0.05, 0.9999, 0), 317.579, 1e-3);
  EXPECT_NEAR(disc_illuminance(L, 0.05, 0.9999, 0.25), 281.467, 1e-3);
  EXPECT_NEAR(disc_illuminance(L, 0.05, 0.9999, std::sqrt(0.125)), 251.171, 1e-3);
}

// An inward Lambertian sphere with a small light inside: the reflected illuminance is the
// same everywhere on the wall, rho Phi / (A (1 - rho)), A = 4 pi R^2.
void check_integrating_sphere(double rho) {
  const std::string text = R"(
materials: {paint: {type: lambert, reflectance: )" +
                           std::to_string(rho) + R"(}}
surfaces: [{type: sphere, center: [0, 0, 0], radius: 1, material: paint, facing: inward}]
lights: [{type: disc, center: [0, 0, 0], normal: [0, 0, -1], radius: 0.001, flux: 1000}]
detectors:
  - {name: top, position: [0, 0, 1], normal: [0, 0, -1]}
  - {name: side, position: [0.6, 0, 0.8], normal: [-0.6, 0, -0.8]}
  - {name: bottom, position: [0, 0, -1], normal: [0, 0, 1]}
  - {name: low, position: [0, -0.8, -0.6], normal: [0, 0.8, 0.6]}
simulation: {histories: 200000, seed: 3}
)";
  const SceneFile f = load_scene_text(text, "sphere");
  const RunResult r = run(f);
  const double expected = rho * 1000 / (4 * kPi * (1 - rho));
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    const Estimate& e = r.detectors[i].indirect;
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << f.scene.detectors[i].name << " rho " << rho;
    EXPECT_LT(e.err, 0.01 * expected);
  }
  EXPECT_EQ(r.detectors[0].direct.mean, 0);  // the light faces down
  EXPECT_GT(r.detectors[2].direct.mean, 0);
  EXPECT_EQ(r.counters.leaked, 0u);
  EXPECT_EQ(r.counters.truncated, 0u);
}

TEST(LocalEstimate, IntegratingSphereHalfReflecting) {
  check_integrating_sphere(0.5);
}
TEST(LocalEstimate, IntegratingSphereNinetyPercent) {
  check_integrating_sphere(0.9);
}

TEST(LocalEstimate, WithoutASpecularPartPolarizedEqualsScalarHistoryByHistory) {
  const SceneFile f = paper_room({{"materials.wall.specular_fraction", "0"}});
  const LocalEstimator estimator(f.scene, f.settings.transport);
  HistoryScores h(f.scene.detectors.size());
  PathCounters counters;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    Rng rng(1, i);
    h.clear();
    estimator.trace(rng, h, counters);
    for (std::size_t k = 0; k < h.pol.size(); ++k)
      ASSERT_EQ(h.pol[k], h.scalar[k]) << i;
  }
  EXPECT_GT(counters.collisions, 20000u);
}

TEST(LocalEstimate, PolarizationChangesSomeHistoriesWithASpecularPart) {
  const SceneFile f = paper_room({{"materials.wall.specular_fraction", "0.8"}});
  const LocalEstimator estimator(f.scene, f.settings.transport);
  HistoryScores h(f.scene.detectors.size());
  PathCounters counters;
  int differing = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    Rng rng(1, i);
    h.clear();
    estimator.trace(rng, h, counters);
    differing += h.pol[4] != h.scalar[4];
  }
  EXPECT_GT(differing, 100);
}

TEST(LocalEstimate, OneAndTwoThreadsGiveIdenticalNumbers) {
  const SceneFile f = paper_room({{"simulation.histories", "70000"}});
  const RunResult one = run(f, 1), two = run(f, 2);
  for (std::size_t i = 0; i < one.detectors.size(); ++i) {
    EXPECT_EQ(one.detectors[i].pol.mean, two.detectors[i].pol.mean);
    EXPECT_EQ(one.detectors[i].pol.err, two.detectors[i].pol.err);
    EXPECT_EQ(one.detectors[i].scalar.mean, two.detectors[i].scalar.mean);
    EXPECT_EQ(one.detectors[i].diff.mean, two.detectors[i].diff.mean);
  }
  EXPECT_EQ(one.counters.collisions, two.counters.collisions);
}

TEST(LocalEstimate, AnotherSeedGivesOtherNumbersWithinTheErrors) {
  const SceneFile a = paper_room(), b = paper_room({{"simulation.seed", "8"}});
  const RunResult ra = run(a), rb = run(b);
  for (std::size_t i = 0; i < ra.detectors.size(); ++i) {
    EXPECT_NE(ra.detectors[i].pol.mean, rb.detectors[i].pol.mean);
    EXPECT_NEAR(ra.detectors[i].pol.mean, rb.detectors[i].pol.mean,
                4 * std::hypot(ra.detectors[i].pol.err, rb.detectors[i].pol.err));
  }
}

TEST(LocalEstimate, PolarizationOffTracksOnlyTheScalarWeight) {
  const SceneFile both = paper_room();
  const SceneFile off = paper_room({{"simulation.polarization", "off"}});
  const RunResult rb = run(both), ro = run(off);
  for (std::size_t i = 0; i < rb.detectors.size(); ++i) {
    EXPECT_EQ(ro.detectors[i].pol.mean, 0);
    // The roulette follows the tracked weights, so the paths differ; the answers may not.
    EXPECT_NEAR(ro.detectors[i].scalar.mean, rb.detectors[i].scalar.mean,
                4 * std::hypot(ro.detectors[i].scalar.err, rb.detectors[i].scalar.err));
    EXPECT_NEAR(ro.detectors[i].indirect.mean + ro.detectors[i].direct.mean,
                ro.detectors[i].scalar.mean, 1e-9);
  }
}

// Fixed-seed regression of the paper room at a = 0.6 (100000 histories, seed 7). These
// numbers change only when the sampling itself changes; then they are regenerated with
//   stokeslux run examples/paper_room.yaml --histories 100000 --seed 7 --out r.json
// after checking that the new numbers agree with these within their errors.
TEST(LocalEstimate, PaperRoomRegressionAtA06) {
  const double expected_pol[9] = {291.28013835980011, 322.99715429380132, 291.55023271420822,
                                  322.78559447015454, 359.94786053531885, 323.05621923802198,
                                  291.24222110156393, 323.0260301175536,  291.52974256832795};
  const double expected_scalar[9] = {291.2781382140713,  322.99379904278925, 291.54667646874969,
                                     322.78275731451089, 359.94423020698088, 323.05252902362997,
                                     291.24061223974132, 323.02293110927371, 291.52689153449631};
  const RunResult r = run(paper_room());
  for (int i = 0; i < 9; ++i) {
    EXPECT_NEAR(r.detectors[i].pol.mean, expected_pol[i], 1e-9 * expected_pol[i]) << i;
    EXPECT_NEAR(r.detectors[i].scalar.mean, expected_scalar[i], 1e-9 * expected_scalar[i]) << i;
    // Sanity: the direct part alone is 251-318 lx and a = 0.6 walls add 10-20 %.
    EXPECT_GT(r.detectors[i].pol.mean, 260);
    EXPECT_LT(r.detectors[i].pol.mean, 380);
  }
}

// The exclusion radius: inside it the kernel's 1 / r^2 is 3 / R^2, its average over the
// ball. A point light 0.1 m from a detector with R = 0.2 scores I cos 3 / R^2 exactly; with
// R = 0.05 the point is outside and scores I cos / r^2.
TEST(LocalEstimate, ExclusionRadiusAveragesTheKernelOverItsBall) {
  for (double R : {0.2, 0.05}) {
    const SceneFile f = load_scene_text(fmt::format(R"(
surfaces: []
lights: [{{type: point, position: [0, 0, 0.1], flux: 1000}}]
detectors: [{{name: d, position: [0, 0, 0], normal: [0, 0.6, 0.8], exclusion_radius: {}}}]
simulation: {{seed: 1, estimator: local}}
)",
                                                    R),
                                        "point");
    const RunResult r = testing::run(f, EstimatorKind::local, 100);
    const double I = 1000 / (4 * kPi), cos_d = 0.8;
    const double expected = R > 0.1 ? I * cos_d * 3 / (R * R) : I * cos_d / 0.01;
    EXPECT_NEAR(r.detectors[0].pol.mean, expected, 1e-12 * expected) << R;
  }
}

// Its bias from a surface near the detector, against the integral: a Lambertian floor
// (reflectance 0.5, a disc of radius 30 m) under a point light at height H = 1 m, the
// detector at h = 0.05 m above it facing down. The floor's radiance is 0.5 I H / (pi
// (rho^2 + H^2)^(3/2)); a floor point at distance r scores L (h / r)^2 / r^2, and inside
// the exclusion ball (r < R) L (h / r)^2 3 / R^2. With R = 0.1 the estimate is biased high
// by about 29 % of the light from the ball's footprint, and the run must show exactly that.
TEST(LocalEstimate, ExclusionRadiusBiasMatchesItsIntegral) {
  const double H = 1, h = 0.05, rho_d = 0.5, I = 1000 / (4 * kPi);
  const auto expected = [&](double R) {
    // Midpoint rule in rho, fine near the detector.
    double sum = 0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) / n, rho = 30 * u * u, drho = 30 * 2 * u / n;
      const double r2 = rho * rho + h * h;
      const double L = rho_d * I * H / (kPi * std::pow(rho * rho + H * H, 1.5));
      const double kernel = r2 < R * R ? 3 / (R * R) : 1 / r2;
      sum += L * (h * h / r2) * kernel * 2 * kPi * rho * drho;
    }
    return sum;
  };
  for (double R : {0.0, 0.1}) {
    const SceneFile f = load_scene_text(fmt::format(R"(
materials: {{floor: {{type: lambert, reflectance: 0.5}}}}
surfaces: [{{type: disc, center: [0, 0, 0], normal: [0, 0, 1], radius: 30, material: floor}}]
lights: [{{type: point, position: [0, 0, 1], flux: 1000}}]
detectors: [{{name: d, position: [0, 0, 0.05], normal: [0, 0, -1], exclusion_radius: {}}}]
simulation: {{seed: 2, estimator: local}}
)",
                                                    R),
                                        "floor");
    const RunResult r = testing::run(f, EstimatorKind::local, 1000000);
    const Estimate& e = r.detectors[0].pol;
    EXPECT_NEAR(e.mean, expected(R), 4 * e.err + 1e-3 * expected(R)) << R;
  }
  // The bias itself, analytic: biased high, by 3 (h / R)^2 ln(R^2 / h^2) - (1 - h^2 / R^2)
  // times pi L(0) (radiance about constant over the footprint).
  const double L0 = rho_d * I / (kPi * H * H);
  const double bias =
      kPi * L0 * (3 * (h * h) / 0.01 * std::log(0.01 / (h * h)) - (1 - h * h / 0.01));
  EXPECT_NEAR(expected(0.1) - expected(0), bias, 0.03 * bias);
  // The run tells the two apart: the bias is about ten standard errors.
  EXPECT_GT(bias, 0);
}

}  // namespace
}  // namespace stokeslux
