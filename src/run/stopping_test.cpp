// Stopping rules: a target relative error and a time limit.

#include <gtest/gtest.h>

#include "io/scene_file.h"
#include "run/runner.h"

namespace stokeslux {
namespace {

const char* kRoom = R"(
materials: {wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors:
  - {position: [0.25, 0.25, 0], normal: [0, 0, 1]}
  - {position: [0.5, 0.5, 0], normal: [0, 0, 1]}
  - {position: [0.2, 0.8, 1], normal: [0, 0, -1]}
)";

RunResult run(const std::vector<Override>& o, int threads = 2) {
  const SceneFile f = load_scene_text(kRoom, "room", o);
  RunSettings s;
  s.simulation = f.settings;
  s.threads = threads;
  return run_simulation(f.scene, s);
}

TEST(Stopping, TargetRelativeErrorStopsWithEveryDetectorBelowIt) {
  const double target = 0.003;
  const RunResult r =
      run({{"simulation.target_rel_error", "0.003"}, {"simulation.estimator", "complete"}});
  EXPECT_EQ(r.stop_reason, StopReason::target_rel_error);
  for (const DetectorResult& d : r.detectors)
    EXPECT_LT(relative_error(d, true), target);
  // It did not run far past the target: the rounds aim at the histories the errors so far
  // predict, so three quarters of them (the same first histories) fall short of it.
  const RunResult shorter = run({{"simulation.histories", std::to_string(r.histories * 3 / 4)},
                                 {"simulation.estimator", "complete"}});
  double worst = 0;
  for (const DetectorResult& d : shorter.detectors)
    worst = std::max(worst, relative_error(d, true));
  EXPECT_GE(worst, target);
}

TEST(Stopping, TargetRunsAreReproducibleAcrossThreadCounts) {
  const std::vector<Override> o = {{"simulation.target_rel_error", "0.002"}};
  const RunResult one = run(o, 1), two = run(o, 2);
  EXPECT_EQ(one.histories, two.histories);
  EXPECT_EQ(one.detectors[1].pol.mean, two.detectors[1].pol.mean);
}

TEST(Stopping, HistoriesCapATargetThatIsNotReached) {
  const RunResult r =
      run({{"simulation.target_rel_error", "1e-6"}, {"simulation.histories", "5000"}});
  EXPECT_EQ(r.stop_reason, StopReason::histories);
  EXPECT_EQ(r.histories, 5000u);
}

TEST(Stopping, TimeLimitStopsAnOpenEndedRun) {
  const RunResult r = run({{"simulation.time_limit", "0.5"}});
  EXPECT_EQ(r.stop_reason, StopReason::time_limit);
  EXPECT_GE(r.seconds, 0.5);
  EXPECT_LT(r.seconds, 30);  // generous for a loaded machine
  EXPECT_GT(r.histories, 0u);
  EXPECT_GT(r.detectors[0].pol.mean, 0);
}

// A slow scene (a history scores 40,000 grid points: a chunk of 1024 histories takes far
// longer than the limit) stops within 5 % of it, the limit being looked at within chunks;
// the histories merged stay a prefix: the same numbers as a run of that many histories.
TEST(Stopping, TimeLimitStopsASlowSceneOnTime) {
  const std::string grid =
      "{type: grid, name: g, corner: [0.005, 0.005, 0], u: [0.99, 0, 0], v: [0, 0.99, 0], "
      "nx: 200, ny: 200}";
  const RunResult r = run(
      {{"detectors.2", grid}, {"simulation.time_limit", "5"}, {"simulation.estimator", "local"}});
  EXPECT_EQ(r.stop_reason, StopReason::time_limit);
  EXPECT_GE(r.seconds, 5);
  EXPECT_LE(r.seconds, 5.25);
  ASSERT_GT(r.histories, 0u);
  EXPECT_LT(r.histories, 1024u * 2) << "the scene is not slow enough to test this";
  const RunResult same = run({{"detectors.2", grid},
                              {"simulation.histories", std::to_string(r.histories)},
                              {"simulation.estimator", "local"}});
  EXPECT_EQ(same.histories, r.histories);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(same.detectors[k].pol.mean, r.detectors[k].pol.mean) << k;
}

}  // namespace
}  // namespace stokeslux
