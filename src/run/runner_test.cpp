#include "run/runner.h"

#include <gtest/gtest.h>

#include "io/scene_file.h"

namespace stokeslux {
namespace {

const char* kScene = R"(
materials: {paint: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: paint, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.999], normal: [0, 0, -1], radius: 0.05, flux: 100}]
detectors: [{position: [0.5, 0.5, 0], normal: [0, 0, 1]}]
)";

TEST(Runner, RunsExactlyTheRequestedHistoriesAndReportsProgress) {
  SceneFile f = load_scene_text(kScene, "box");
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.histories = 1500;  // not a multiple of the chunk size
  std::vector<Progress> seen;
  s.progress = [&](const Progress& p) { seen.push_back(p); };
  const RunResult r = run_simulation(f.scene, s);
  EXPECT_EQ(r.histories, 1500u);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back().done, 1500u);
  EXPECT_EQ(seen.back().total, 1500u);
  EXPECT_GT(r.detectors[0].pol.mean, 0);
  EXPECT_GT(r.detectors[0].pol.err, 0);
  EXPECT_GE(r.threads, 1);
}

}  // namespace
}  // namespace stokeslux
