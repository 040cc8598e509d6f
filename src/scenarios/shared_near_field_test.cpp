// complete's near passes with shared light paths (transport/complete.h): in a room without
// delta or null lobes the near-field vertex takes its light from the history's forward
// paths. They must give what the local estimate alone and the backward walks give,
// polarized, scalar and dE, beside Lambertian walls, a rough aluminium wall and a glossy
// (rough coated) one, in a corner, and facing a corner next to the floor (where much of the
// light reaching the near-field vertex comes from surfaces next to it), lit by a point
// light and an area light.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/test_scenes.h"
#include "transport/complete.h"

namespace stokeslux {
namespace {

constexpr const char* kRoom = R"(
materials:
  floor: {type: lambert, reflectance: 0.3}
  wall: {type: lambert, reflectance: 0.6}
  alu: {type: rough_fresnel, ior: aluminium, roughness: 0.3}
  glossy: {type: mix, specular_fraction: 0.5, ior: 1.5, diffuse_reflectance: 0.5, roughness: 0.2}
surfaces:
  - {type: rect, center: [1, 0.75, 0], u: [1, 0, 0], v: [0, 0.75, 0], material: floor}
  - {type: rect, center: [1, 0.75, 1.2], u: [0, 0.75, 0], v: [1, 0, 0], material: wall}
  - {type: rect, center: [1, 0, 0.6], u: [0, 0, 0.6], v: [1, 0, 0], material: wall}
  - {type: rect, center: [1, 1.5, 0.6], u: [1, 0, 0], v: [0, 0, 0.6], material: glossy}
  - {type: rect, center: [0, 0.75, 0.6], u: [0, 0.75, 0], v: [0, 0, 0.6], material: alu}
  - {type: rect, center: [2, 0.75, 0.6], u: [0, 0, 0.6], v: [0, 0.75, 0], material: wall}
lights:
  - {type: point, position: [0.6, 0.5, 1.1], flux: 1000}
  - {type: rect, center: [1.4, 0.9, 1.19], u: [0.5, 0, 0], v: [0, 0.5, 0], flux: 1000}
detectors:
  - {name: middle, position: [1, 0.75, 0.3], normal: [0, 0, 1]}
  - {name: by_wall, position: [1, 0.05, 0.3], normal: [0, 0, 1]}
  - {name: by_alu, position: [0.05, 0.75, 0.3], normal: [0, 0, 1]}
  - {name: by_glossy, position: [1, 1.45, 0.3], normal: [0, 0, 1]}
  - {name: corner, position: [1.95, 0.06, 0.3], normal: [0, 0, 1]}
  - {name: facing_alu, position: [0.1, 0.75, 0.6], normal: [-1, 0, 0]}
  - {name: low_corner, position: [1.92, 0.08, 0.04], normal: [0.70710678, -0.70710678, 0]}
simulation: {histories: 1000, seed: 5, polarization: both}
)";

TEST(SharedNearField, AgreesWithTheLocalEstimateAndTheBackwardWalks) {
  const SceneFile shared = load_scene_text(kRoom, "shared");
  {
    const CompleteEstimator estimator(shared.scene, TransportOptions{});
    EXPECT_TRUE(estimator.shares_light_vertices());
  }
  constexpr std::uint64_t kHistories = 40000;
  const RunResult near = testing::run(shared, EstimatorKind::complete, kHistories);
  const RunResult fixed =
      testing::run(load_scene_text(kRoom, "fixed", {{"simulation.near_field", "0.3"}}),
                   EstimatorKind::complete, kHistories);
  const RunResult local =
      testing::run(load_scene_text(kRoom, "local", {{"simulation.near_field", "off"}}),
                   EstimatorKind::complete, kHistories);
  const RunResult backward = testing::run(shared, EstimatorKind::backward, kHistories);
  testing::expect_agreement(near, local, "shared near fields and the local estimate");
  testing::expect_agreement(fixed, local, "shared near fields of 0.3 m and the local estimate");
  testing::expect_agreement(near, backward, "shared near fields and backward");
  testing::expect_agreement(fixed, backward, "shared near fields of 0.3 m and backward");
  for (std::size_t i = 0; i < near.detectors.size(); ++i) {
    // The auto radius gives every point here a near field, the ones facing a wall a hand's
    // width away too (their view is all near: the room's scale is taken behind them too).
    EXPECT_LT(near.detectors[i].pol.err, 0.02 * near.detectors[i].pol.mean) << i;
    const DetectorResult& d = fixed.detectors[i];
    // Sanity: lit (2,000 lm in 2 x 1.5 m: tens to hundreds of lux), and known to a few per
    // cent.
    EXPECT_GT(d.pol.mean, 20) << i;
    EXPECT_LT(d.pol.mean, 3000) << i;
    EXPECT_LT(d.pol.err, 0.05 * d.pol.mean) << i;
    // The near passes took light the local estimate would have scored, and less noisily
    // beside the walls.
    if (i > 0) {
      EXPECT_LT(d.pol.err, local.detectors[i].pol.err) << i;
    }
  }
  // The rough aluminium polarizes what it reflects: dE is measured somewhere.
  bool some_de = false;
  for (const DetectorResult& d : near.detectors)
    some_de = some_de || std::fabs(d.diff.mean) > 4 * d.diff.err;
  EXPECT_TRUE(some_de);
}

// With sampler rqmc (each light's path its own Sobol' point, the near passes' gathering
// from those paths): the errors from the randomizations against the scatter of 30 runs of
// other seeds (the mean square error reported over the mean square deviation, summed over
// the seven points; the scatter's uncertainty is about 26 % of it, so 0.5 and 2 are far;
// measured 0.80),
// and the runs' mean against the backward walks.
TEST(SharedNearField, ByRqmcHasErrorsMatchingTheScatterOfRuns) {
  constexpr int kSeeds = 30;
  const std::size_t n = 7;
  std::vector<double> sum(n), sum2(n), reported(n);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult r = testing::run_unscaled(
        load_scene_text(
            kRoom, "rqmc",
            {{"simulation.sampler", "rqmc"}, {"simulation.seed", std::to_string(40 + seed)}}),
        EstimatorKind::complete, 2048);
    ASSERT_EQ(r.detectors.size(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const Estimate& e = r.detectors[i].pol;
      sum[i] += e.mean;
      sum2[i] += e.mean * e.mean;
      reported[i] += e.err * e.err / kSeeds;
    }
  }
  const RunResult backward =
      testing::run(load_scene_text(kRoom, "backward"), EstimatorKind::backward, 40000);
  double scatter = 0, told = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = sum[i] / kSeeds;
    scatter += (sum2[i] / kSeeds - m * m) * kSeeds / (kSeeds - 1);
    told += reported[i];
    const Estimate& b = backward.detectors[i].pol;
    EXPECT_NEAR(m, b.mean, 4 * std::sqrt(reported[i] / kSeeds + b.err * b.err)) << i;
  }
  EXPECT_GT(told / scatter, 0.5);
  EXPECT_LT(told / scatter, 2.0);
}

// A delta lobe anywhere (a pane) keeps the walk on: light can reach a near-field vertex by
// a specular reflection, which no light vertex sends.
TEST(SharedNearField, ADeltaLobeKeepsTheWalkOn) {
  std::string text =
      testing::replaced(kRoom, "  floor:", "  pane: {type: thin_dielectric, ior: 1.5}\n  floor:");
  text = testing::replaced(
      text, "lights:",
      "  - {type: rect, center: [1, 0.4, 0.8], u: [0.2, 0, 0], v: [0, 0, 0.2], material: pane}\n"
      "lights:");
  const SceneFile f = load_scene_text(text, "pane");
  EXPECT_FALSE(CompleteEstimator(f.scene, TransportOptions{}).shares_light_vertices());
  // Without near fields there is nothing to share.
  TransportOptions off;
  off.near_field_radius = 0;
  EXPECT_FALSE(CompleteEstimator(load_scene_text(kRoom, "off").scene, off).shares_light_vertices());
}

}  // namespace
}  // namespace stokeslux
