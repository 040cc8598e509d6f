#include "run/estimator_choice.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "io/scene_file.h"

namespace stokeslux {
namespace {

// A room with a glossy floor (complete and backward are the candidates) and one without
// anything specular (local too), each with an illuminance grid.
const char* kGlossy = R"(
materials:
  paint: {type: lambert, reflectance: 0.5}
  floor: {type: mix, specular_fraction: 0.3, ior: 1.5, diffuse_reflectance: 0.3}
surfaces:
  - {type: box, min: [0, 0, 0], max: [4, 3, 2.5], material: paint, facing: inward}
  - {type: rect, center: [2, 1.5, 0.001], u: [2, 0, 0], v: [0, 1.5, 0], material: floor}
lights: [{type: disc, center: [2, 1.5, 2.49], normal: [0, 0, -1], radius: 0.2, flux: 2000}]
detectors:
  - {type: grid, name: plane, corner: [0.5, 0.5, 0.8], u: [3, 0, 0], v: [0, 2, 0], nx: 4, ny: 3}
simulation: {estimator: auto, histories: 20000}
)";

const char* kMatte = R"(
materials: {paint: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [4, 3, 2.5], material: paint, facing: inward}]
lights: [{type: disc, center: [2, 1.5, 2.49], normal: [0, 0, -1], radius: 0.2, flux: 2000}]
detectors: [{position: [2, 1.5, 0], normal: [0, 0, 1]}, {position: [1, 2, 0.8], normal: [0, 0, 1]}]
simulation: {estimator: auto, histories: 20000}
)";

TEST(EstimatorChoice, TheCandidatesAreTheEstimatorsThatFindAllTheLight) {
  const SceneFile glossy = load_scene_text(kGlossy, "glossy");
  EXPECT_TRUE(glossy.settings.estimator_auto);
  EXPECT_EQ(glossy.settings.estimator, EstimatorKind::complete);  // checked as complete
  EXPECT_EQ(auto_candidates(glossy.scene),
            (std::vector<EstimatorKind>{EstimatorKind::complete, EstimatorKind::backward}));
  const SceneFile matte = load_scene_text(kMatte, "matte");
  EXPECT_EQ(auto_candidates(matte.scene),
            (std::vector<EstimatorKind>{EstimatorKind::complete, EstimatorKind::backward,
                                        EstimatorKind::local}));
  SimulationSettings s;
  s.histories = 100000;
  EXPECT_EQ(pilot_histories(s), 781u);
  s.histories = 1000;
  EXPECT_EQ(pilot_histories(s), 256u);
  s.histories = 10'000'000;
  EXPECT_EQ(pilot_histories(s), 4096u);
}

// auto picks the pilot with the least seconds x RMS^2 and then gives, to the bit, the run
// of the estimator it picked.
TEST(EstimatorChoice, AutoRunsThePickedEstimatorAsARunNamingIt) {
  for (const char* text : {kGlossy, kMatte}) {
    const SceneFile f = load_scene_text(text, "room");
    RunSettings s;
    s.simulation = f.settings;
    s.threads = 1;
    std::set<std::string> stages;  // the pilots' progress says what it is
    s.progress = [&](const Progress& p) { stages.insert(p.stage); };
    const RunResult r = run_simulation(f.scene, s);
    EXPECT_TRUE(stages.count("estimator auto, pilot of complete"));
    EXPECT_TRUE(stages.count("estimator auto, pilot of backward"));
    EXPECT_TRUE(stages.count(""));  // the run itself
    ASSERT_TRUE(r.estimator_choice.made);
    EXPECT_FALSE(r.settings.estimator_auto);
    EXPECT_EQ(r.settings.estimator, r.estimator_choice.picked);
    ASSERT_EQ(r.estimator_choice.trials.size(), auto_candidates(f.scene).size());
    double best = std::numeric_limits<double>::infinity();
    EstimatorKind argmin = EstimatorKind::complete;
    for (const EstimatorTrial& t : r.estimator_choice.trials) {
      EXPECT_EQ(t.histories, pilot_histories(s.simulation));
      EXPECT_GT(t.seconds, 0);
      EXPECT_GT(t.rms_rel_error, 0);
      EXPECT_LT(t.rms_rel_error, 0.5);
      if (t.seconds_to_one_percent() < best) {
        best = t.seconds_to_one_percent();
        argmin = t.estimator;
      }
    }
    EXPECT_EQ(r.estimator_choice.picked, argmin);
    RunSettings named = s;
    named.simulation.estimator_auto = false;
    named.simulation.estimator = r.estimator_choice.picked;
    const RunResult n = run_simulation(f.scene, named);
    EXPECT_FALSE(n.estimator_choice.made);
    ASSERT_EQ(n.detectors.size(), r.detectors.size());
    EXPECT_EQ(n.histories, r.histories);
    for (std::size_t k = 0; k < r.detectors.size(); ++k) {
      EXPECT_EQ(n.detectors[k].pol.mean, r.detectors[k].pol.mean) << k;
      EXPECT_EQ(n.detectors[k].pol.err, r.detectors[k].pol.err) << k;
      EXPECT_EQ(n.detectors[k].scalar.mean, r.detectors[k].scalar.mean) << k;
    }
  }
}

// Cameras alone: no detector to measure, no pilots; the run is complete's.
TEST(EstimatorChoice, ASceneOfCamerasAloneRunsCompleteWithoutPilots) {
  const SceneFile f = load_scene_text(R"(
materials: {paint: {type: lambert, reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [4, 3, 2.5], material: paint, facing: inward}]
lights: [{type: disc, center: [2, 1.5, 2.49], normal: [0, 0, -1], radius: 0.2, flux: 2000}]
detectors:
  - {type: camera, name: view, position: [3, 2, 1.5], look_at: [1, 1, 1], fov: 60,
     width: 8, height: 6, samples: 2}
simulation: {estimator: auto}
)",
                                      "cameras");
  ASSERT_TRUE(f.scene.detectors.empty());
  ASSERT_EQ(f.scene.cameras.size(), 1u);
  RunSettings s;
  s.simulation = f.settings;
  s.threads = 1;
  const RunResult r = run_simulation(f.scene, s);
  EXPECT_FALSE(r.estimator_choice.made);
  EXPECT_EQ(r.settings.estimator, EstimatorKind::complete);
  ASSERT_EQ(r.cameras.size(), 1u);
}

TEST(EstimatorChoice, AutoCannotResumeACheckpoint) {
  const SceneFile f = load_scene_text(kMatte, "matte");
  RunSettings s;
  s.simulation = f.settings;
  RunState state(run_layout(s.simulation), f.scene.detectors.size());
  s.resume = &state;
  EXPECT_THROW(run_simulation(f.scene, s), std::invalid_argument);
}

}  // namespace
}  // namespace stokeslux
