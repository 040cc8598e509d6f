// Independent estimators must agree (issue: the complete estimate). The forward local
// estimate plus the specular-first backward walks (complete) against the pure backward
// estimator, on the paper room, polarized and scalar, at all nine points.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "scenarios/test_scenes.h"
#include "transport/complete.h"

namespace stokeslux {
namespace {

using testing::paper_room;
using testing::run;

void expect_agree(const Estimate& a, const Estimate& b, const std::string& what) {
  const double sigma = std::hypot(a.err, b.err);
  EXPECT_NEAR(a.mean, b.mean, 4 * sigma) << what;
  EXPECT_GT(a.err, 0) << what;
}

void cross_validate(const std::string& a, std::uint64_t histories) {
  const SceneFile f = paper_room({{"materials.wall.specular_fraction", a}});
  const RunResult complete = run(f, EstimatorKind::complete, histories);
  const RunResult backward = run(f, EstimatorKind::backward, histories);
  for (std::size_t i = 0; i < complete.detectors.size(); ++i) {
    const std::string what = "a = " + a + ", " + f.scene.detectors[i].name;
    const DetectorResult &c = complete.detectors[i], &b = backward.detectors[i];
    expect_agree(c.pol, b.pol, what + " polarized");
    expect_agree(c.scalar, b.scalar, what + " scalar");
    if (c.diff.err > 0 || b.diff.err > 0) {
      EXPECT_NEAR(c.diff.mean, b.diff.mean, 4 * std::hypot(c.diff.err, b.diff.err)) << what;
    }
    expect_agree(c.direct, b.direct, what + " direct");
    // Sanity: the direct light alone is 251-318 lx; walls reflecting half add at most 60 %.
    EXPECT_GT(c.pol.mean, 250) << what;
    EXPECT_LT(c.pol.mean, 520) << what;
  }
}

TEST(CrossValidation, CompleteAndBackwardAgreeWithoutSpecularPart) {
  cross_validate("0", 60000);
}
TEST(CrossValidation, CompleteAndBackwardAgreeAtA06) {
  cross_validate("0.6", 150000);
}
TEST(CrossValidation, CompleteAndBackwardAgreeInThePureSpecularRoom) {
  cross_validate("1", 150000);
}

TEST(CrossValidation, AllThreeAgreeWithoutSpecularPart) {
  const SceneFile f = paper_room({{"materials.wall.specular_fraction", "0"}});
  const RunResult local = run(f, EstimatorKind::local, 100000);
  const RunResult complete = run(f, EstimatorKind::complete, 100000);
  const RunResult plain =
      run(paper_room({{"materials.wall.specular_fraction", "0"}, {"simulation.near_field", "off"}}),
          EstimatorKind::complete, 100000);
  const RunResult backward = run(f, EstimatorKind::backward, 60000);
  testing::expect_agreement(complete, local, "complete (near fields) and local");
  for (std::size_t i = 0; i < local.detectors.size(); ++i) {
    // Nothing specular to add and no near fields: complete is the local estimate, history
    // by history.
    EXPECT_EQ(plain.detectors[i].pol.mean, local.detectors[i].pol.mean);
    EXPECT_EQ(plain.detectors[i].local_pol.mean, local.detectors[i].pol.mean);
    expect_agree(local.detectors[i].pol, backward.detectors[i].pol, f.scene.detectors[i].name);
    expect_agree(local.detectors[i].scalar, backward.detectors[i].scalar,
                 f.scene.detectors[i].name);
  }
}

TEST(CrossValidation, CompleteFindsTheIndirectLightTheLocalEstimateMissesAtAEquals1) {
  const SceneFile f = paper_room({{"materials.wall.specular_fraction", "1"}});
  const RunResult local = run(f, EstimatorKind::local, 100000);
  const RunResult complete = run(f, EstimatorKind::complete, 100000);
  for (std::size_t i = 0; i < local.detectors.size(); ++i) {
    const std::string name = f.scene.detectors[i].name;
    EXPECT_EQ(local.detectors[i].indirect.mean, 0) << name;  // no diffuse vertex at all
    const Estimate& ind = complete.detectors[i].indirect;
    EXPECT_GT(ind.mean, 10 * ind.err) << name;
    // Fresnel walls (R >= 4 %) reflect at least a few per cent of the direct light back.
    EXPECT_GT(ind.mean, 0.03 * complete.detectors[i].direct.mean) << name;
    EXPECT_EQ(complete.detectors[i].local_pol.mean, local.detectors[i].pol.mean) << name;
  }
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// Mirror-image chains (specular_chain_depth K) repartition the specular paths between
// connections and hits without changing what is counted: complete with K = 0, 1, 2, 3 and
// backward with K = 1 agree at all nine paper-room points, polarized, scalar and dE.
TEST(CrossValidation, MirrorImageChainsOfEveryDepthAgree) {
  for (const char* a : {"0.6", "1"}) {
    struct Run {
      EstimatorKind kind;
      const char* depth;
      std::uint64_t histories;
    };
    const Run runs[] = {{EstimatorKind::complete, "0", 100000},
                        {EstimatorKind::complete, "1", 20000},
                        {EstimatorKind::complete, "2", 6000},
                        {EstimatorKind::complete, "3", 3000},
                        {EstimatorKind::backward, "1", 20000}};
    std::vector<RunResult> results;
    for (const Run& r : runs) {
      const SceneFile f = testing::paper_room({{"materials.wall.specular_fraction", a},
                                               {"simulation.specular_chain_depth", r.depth},
                                               {"simulation.seed", "21"}});
      // The backward walks find dE on rare specular paths: below 20,000 histories (a
      // sanitizer build's quarter) its error is not yet trustworthy, so it keeps them all.
      results.push_back(r.kind == EstimatorKind::backward
                            ? testing::run_unscaled(f, r.kind, r.histories)
                            : testing::run(f, r.kind, r.histories));
    }
    for (std::size_t x = 0; x < results.size(); ++x)
      for (std::size_t y = x + 1; y < results.size(); ++y)
        testing::expect_agreement(
            results[x], results[y],
            std::string("a = ") + a + ", runs " + std::to_string(x) + " and " + std::to_string(y));
    // The chains are worth it: at the centre, K = 1 has a smaller error with fewer histories.
    EXPECT_LT(results[1].detectors[4].pol.err, results[0].detectors[4].pol.err);
  }
}

// The specular part of complete made a fraction of the histories (a probability) or
// several times per history scores 1 / split of each pass: every split gives the same
// answer within the errors, at all nine points, polarized, scalar and dE, and the balance
// chosen from the pilot round gives the local part the work where it is the noisier part
// (a = 0.3) and the specular part where that is (a = 1).
TEST(CrossValidation, EverySpecularSplitGivesTheSameAnswer) {
  for (const char* a : {"0.6", "1"}) {
    std::vector<RunResult> results;
    for (const char* split : {"1", "0.25", "3", "auto"})
      results.push_back(run(paper_room({{"materials.wall.specular_fraction", a},
                                        {"simulation.specular_split", split},
                                        {"simulation.seed", "23"}}),
                            EstimatorKind::complete, 40000));
    for (std::size_t x = 1; x < results.size(); ++x)
      testing::expect_agreement(results[0], results[x],
                                std::string("a = ") + a + ", split run " + std::to_string(x));
    EXPECT_EQ(results[1].specular_split, std::vector<double>(9, 0.25));
    EXPECT_EQ(results[2].specular_split, std::vector<double>(9, 3.0));
  }
}

TEST(CrossValidation, BalancedSplitFollowsWhereTheVarianceIs) {
  const auto balanced = [](const char* a, const char* polarization) {
    return run(paper_room({{"materials.wall.specular_fraction", a},
                           {"simulation.polarization", polarization}}),
               EstimatorKind::complete, 8192)
        .specular_split;
  };
  // E_pol alone: the local part is the noisier at a = 0.6 (less than a pass per history at
  // every point, under half a pass on average; the pilot's 8,192 histories leave single
  // points scattered), the specular part at a = 1.
  const std::vector<double> mixed = balanced("0.6", "on");
  for (double s : mixed)
    EXPECT_LT(s, 1.0);
  EXPECT_LT(std::accumulate(mixed.begin(), mixed.end(), 0.0) / mixed.size(), 0.45);
  const std::vector<double> pure = balanced("1", "on");
  EXPECT_GT(*std::max_element(pure.begin(), pure.end()), 1.5);
  // With dE reported, at least half the passes remain (dE lives in the specular part).
  for (double s : balanced("0.6", "both"))
    EXPECT_GE(s, 0.45);
  // The paper's diffuse room has no specular part to balance (and none to report).
  EXPECT_TRUE(balanced("0", "both").empty());
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The paper room with detectors close to its walls, one behind a thin pane, and one in
// a corner: complete's near fields (their last reflections counted by near passes, not by
// the local estimate) of any radius give what the local estimate alone gives and what the
// backward walks give, polarized, scalar and dE, and the auto radius gives the detectors
// near a wall a near field.
TEST(CrossValidation, NearFieldsCountWhatTheLocalEstimateLeavesOut) {
  std::string text =
      testing::replaced(testing::kPaperRoom, "simulation:",
                        "  - {name: wall, position: [0.03, 0.5, 0.4], normal: [0, 1, 0]}\n"
                        "  - {name: corner, position: [0.04, 0.03, 0.02], normal: [0, 0, 1]}\n"
                        "  - {name: glazed, position: [0.5, 0.97, 0.5], normal: [0, -1, 0]}\n"
                        "simulation:");
  text = testing::replaced(text, "  black:", "  pane: {type: thin_dielectric, ior: 1.5}\n  black:");
  text = testing::replaced(
      text, "lights:",
      "  - {type: rect, center: [0.5, 0.94, 0.5], u: [0.2, 0, 0], v: [0, 0, 0.2], material: pane}\n"
      "lights:");
  std::vector<RunResult> results;
  for (const char* near : {"off", "0.3", "auto"})
    results.push_back(run(load_scene_text(text, "near", {{"simulation.near_field", near}}),
                          EstimatorKind::complete, 40000));
  const RunResult backward = run(load_scene_text(text, "near"), EstimatorKind::backward, 40000);
  for (std::size_t x = 1; x < results.size(); ++x)
    testing::expect_agreement(results[0], results[x], "near field run " + std::to_string(x));
  testing::expect_agreement(results[1], backward, "near field 0.3 and backward");
  const SceneFile f = load_scene_text(text, "near");
  const std::vector<double> radius = near_field_radii(f.scene, -1);
  ASSERT_EQ(radius.size(), 12u);
  EXPECT_GT(radius[9], 0.03);   // 3 cm from the wall beside it
  EXPECT_GT(radius[10], 0.02);  // the corner
  // Fixed: every detector's; off: none.
  EXPECT_EQ(near_field_radii(f.scene, 0.3), std::vector<double>(12, 0.3));
  EXPECT_EQ(near_field_radii(f.scene, 0), std::vector<double>(12, 0.0));
  // The near passes found light (the corner's near field holds three walls).
  EXPECT_NE(results[1].detectors[10].pol.mean, results[0].detectors[10].pol.mean);
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The auto radius takes the room's scale, not what lies beside the detector: 5 cm from
// two walls of the paper room (a corner, half its view two walls) the near field reaches
// about as far as 5 cm from one wall, far beyond the walls beside it.
TEST(CrossValidation, ACornersNearFieldReachesAsFarAsAWallsPoints) {
  const std::string text =
      testing::replaced(testing::kPaperRoom, "simulation:",
                        "  - {name: corner, position: [0.05, 0.05, 0.3], normal: [0, 0, 1]}\n"
                        "  - {name: wall, position: [0.05, 0.5, 0.3], normal: [0, 0, 1]}\n"
                        "simulation:");
  const SceneFile f = load_scene_text(text, "corner");
  const std::vector<double> radius = near_field_radii(f.scene, -1);
  ASSERT_EQ(radius.size(), 11u);
  const double corner = radius[9], wall = radius[10];
  EXPECT_GT(corner, 4 * 0.05);
  EXPECT_GT(corner, 0.75 * wall);
  EXPECT_LT(corner, 0.5);  // not the whole room
}

}  // namespace
}  // namespace stokeslux
