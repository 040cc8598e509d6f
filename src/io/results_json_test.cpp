// The results JSON streamed a detector at a time is the document results_to_json builds.
#include "io/results_json.h"

#include <gtest/gtest.h>

#include <sstream>

#include "io/scene_file.h"

namespace stokeslux {
namespace {

TEST(ResultsJson, StreamedEqualsTheDocument) {
  const SceneFile f = load_scene_text(R"(
surfaces: []
lights: [{type: point, position: [0, 0, 1], flux: 100}]
detectors:
  - {name: a, position: [0, 0, 0], normal: [0, 0, 1]}
  - {type: grid, name: g, corner: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], nx: 2, ny: 3}
)",
                                      "s.yaml");
  RunResult r;
  r.settings = f.settings;
  r.histories = 10;
  r.seconds = 0.5;
  for (std::size_t i = 0; i < f.scene.detectors.size(); ++i) {
    DetectorResult d;
    d.pol = {1.0 + i, 0.1};
    d.scalar = {1.5 + i, 0.2};
    d.checks.scored = true;
    d.checks.trend_points = static_cast<int>(i);
    r.detectors.push_back(d);
  }
  r.grids.push_back({});
  std::ostringstream out;
  write_results_json(out, f.scene, r, "s.yaml");
  const nlohmann::ordered_json doc = results_to_json(f.scene, r, "s.yaml");
  EXPECT_EQ(nlohmann::ordered_json::parse(out.str()), doc);
  EXPECT_EQ(out.str(), doc.dump(2) + "\n");
  // No detectors at all (an empty array) still parses.
  r.detectors.clear();
  std::ostringstream empty;
  write_results_json(empty, f.scene, r, "s.yaml");
  EXPECT_EQ(nlohmann::ordered_json::parse(empty.str())["detectors"].size(), 0u);
}

TEST(ResultsJson, SaysTheSamplerAndWhatItsErrorsRestOn) {
  const SceneFile f = load_scene_text(R"(
surfaces: []
lights: [{type: point, position: [0, 0, 1], flux: 100}]
detectors: [{name: a, position: [0, 0, 0], normal: [0, 0, 1]}]
)",
                                      "s.yaml");
  RunResult r;
  r.settings = f.settings;
  r.histories = 1000;
  r.detectors.push_back({});
  nlohmann::ordered_json j = results_to_json(f.scene, r, "s.yaml");
  EXPECT_EQ(j["sampler"], "random");
  EXPECT_FALSE(j.contains("randomizations"));
  EXPECT_EQ(j["error_degrees_of_freedom"], 999);
  r.settings.randomizations = 32;
  j = results_to_json(f.scene, r, "s.yaml");
  EXPECT_EQ(j["sampler"], "rqmc");
  EXPECT_EQ(j["randomizations"], 32);
  EXPECT_EQ(j["error_degrees_of_freedom"], 31);
}

}  // namespace
}  // namespace stokeslux
