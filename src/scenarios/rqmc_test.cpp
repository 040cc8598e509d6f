// Randomized quasi-Monte Carlo (simulation.sampler: rqmc, core/history_streams.h): the
// same answers as independent histories within 4 combined standard errors, on the paper
// room, the office, a daylight room (the 100-luminaire room is in transport's
// estimators_test); errors from the randomizations that match the scatter of independent
// runs over 30 seeds; and numbers that do not depend on the threads.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

using namespace testing;

const Override kRqmc{"simulation.sampler", "rqmc"};

SceneFile example(const std::string& file, std::vector<Override> o) {
  return load_scene_file(std::string(STOKESLUX_SOURCE_DIR) + "/examples/" + file, o);
}

void expect_same_light(const SceneFile& plain, const SceneFile& rqmc, EstimatorKind k,
                       std::uint64_t histories, const std::string& what) {
  const RunResult a = run(plain, k, histories), b = run(rqmc, k, histories);
  ASSERT_EQ(a.detectors.size(), b.detectors.size());
  ASSERT_EQ(b.settings.randomizations, kDefaultRandomizations);
  for (std::size_t i = 0; i < a.detectors.size(); ++i) {
    const DetectorResult &x = a.detectors[i], &y = b.detectors[i];
    const std::string at = what + " " + plain.scene.detectors[i].name;
    EXPECT_NEAR(x.pol.mean, y.pol.mean, 4 * std::hypot(x.pol.err, y.pol.err)) << at;
    EXPECT_NEAR(x.scalar.mean, y.scalar.mean, 4 * std::hypot(x.scalar.err, y.scalar.err)) << at;
    EXPECT_NEAR(x.diff.mean, y.diff.mean, 4 * std::hypot(x.diff.err, y.diff.err)) << at;
    if (x.pol.mean > 0) {
      EXPECT_GT(y.pol.err, 0) << at;
      EXPECT_LT(y.pol.err, 0.2 * y.pol.mean) << at;  // sanity: a few per cent at most
    }
  }
}

TEST(Rqmc, PaperRoomAgreesWithIndependentHistories) {
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward})
    expect_same_light(paper_room({{"simulation.seed", "3"}}),
                      paper_room({{"simulation.seed", "3"}, kRqmc}), k, 20000,
                      std::string("paper room, ") + estimator_name(k));
}

TEST(Rqmc, OfficeAgreesWithIndependentHistories) {
  expect_same_light(example("office/office.yaml", {{"simulation.seed", "5"}}),
                    example("office/office.yaml", {{"simulation.seed", "5"}, kRqmc}),
                    EstimatorKind::complete, 3000, "office");
}

TEST(Rqmc, DaylightRoomAgreesWithIndependentHistories) {
  // A clear sky and the sun through a window: the walks that find the sun after a specular
  // bounce are the test of the sampler's pairs (core/sobol.h).
  expect_same_light(example("daylight/daylight.yaml", {{"simulation.seed", "6"}}),
                    example("daylight/daylight.yaml", {{"simulation.seed", "6"}, kRqmc}),
                    EstimatorKind::backward, 4096, "daylight room");
}

// The randomizations' standard error against the scatter of 30 runs of other seeds: per
// detector the mean square error reported over the mean square deviation of the 30
// results from their mean. The scatter's own uncertainty is sqrt(2 / 29) = 26 % of it
// per detector; summed over the nine correlated points it stays near that, so bounds of
// 0.5 and 2 are 2.5 sigma and more away. Errors computed as if the histories were
// independent (RQMC's points are not) give ratios of 1.5 (backward) and 2.9 (complete)
// here; the 100-luminaire room's test (estimators_test), where the points gain most,
// tells them apart by far more.
void expect_honest_errors(EstimatorKind k, std::uint64_t histories) {
  constexpr int kSeeds = 30;
  std::vector<double> sum(9), sum2(9), reported(9);
  for (int s = 1; s <= kSeeds; ++s) {
    const RunResult r = run_unscaled(
        paper_room({{"simulation.seed", std::to_string(100 + s)}, kRqmc}), k, histories);
    for (std::size_t i = 0; i < 9; ++i) {
      const Estimate& e = r.detectors[i].pol;
      sum[i] += e.mean;
      sum2[i] += e.mean * e.mean;
      reported[i] += e.err * e.err / kSeeds;
    }
  }
  double scatter = 0, told = 0;
  for (std::size_t i = 0; i < 9; ++i) {
    const double m = sum[i] / kSeeds;
    scatter += (sum2[i] / kSeeds - m * m) * kSeeds / (kSeeds - 1);
    told += reported[i];
  }
  EXPECT_GT(told / scatter, 0.5) << estimator_name(k);
  EXPECT_LT(told / scatter, 2.0) << estimator_name(k);
}

TEST(Rqmc, ErrorsFromRandomizationsMatchTheScatterOfIndependentRuns) {
  expect_honest_errors(EstimatorKind::backward, 2048);
  expect_honest_errors(EstimatorKind::complete, 2048);
}

TEST(Rqmc, NumbersDoNotDependOnTheThreads) {
  const SceneFile f =
      paper_room({{"simulation.histories", "9000"}, {"simulation.estimator", "complete"}, kRqmc});
  const RunResult one = run(f, 1), three = run(f, 3);
  for (std::size_t i = 0; i < one.detectors.size(); ++i) {
    EXPECT_EQ(one.detectors[i].pol.mean, three.detectors[i].pol.mean) << i;
    EXPECT_EQ(one.detectors[i].pol.err, three.detectors[i].pol.err) << i;
    EXPECT_EQ(one.detectors[i].diff.err, three.detectors[i].diff.err) << i;
  }
}

}  // namespace
}  // namespace stokeslux
