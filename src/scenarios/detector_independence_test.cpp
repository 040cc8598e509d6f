// A detector's result is a function of the scene's light, the seed, the histories and the
// detector itself: adding, removing or reordering other detectors leaves it unchanged, to
// the last bit, in every estimator. The forward path of a history is shared by all
// detectors; each detector's backward walks draw from a stream of their own, keyed by the
// history and the detector's name (Rng::derived). complete's automatic split is the one
// exception by design: it balances the passes over all detectors at once (the local part's
// cost is shared), so it is pinned here with specular_split.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

// The paper room (a = 0.6: specular paths for complete's passes and backward's chains), with
// `detectors`.
std::string room(std::string detectors, const std::string& estimator) {
  // The local estimate cannot score a pinhole: no luminance detector there.
  if (estimator == "local") {
    const std::size_t at = detectors.find("  - {type: luminance");
    detectors.erase(at, detectors.find('\n', at) + 1 - at);
  }
  std::string text = testing::kPaperRoom;
  text = text.substr(0, text.find("detectors:"));
  return text + "detectors:\n" + detectors +
         "simulation: {histories: 3000, seed: 11, estimator: " + estimator +
         ", specular_split: 2, polarization: both}\n";
}

const char* kAll = R"(  - {name: P11, position: [0.25, 0.25, 0], normal: [0, 0, 1]}
  - {name: wall, position: [0.999, 0.5, 0.5], normal: [-1, 0, 0]}
  - {type: grid, name: floor, corner: [0.1, 0.1, 0.01], u: [0.8, 0, 0], v: [0, 0.8, 0], nx: 3, ny: 2}
  - {type: luminance, name: eye, position: [0.5, 0.5, 0.5], direction: [1, 0.2, -0.3]}
  - {name: P22, position: [0.50, 0.50, 0], normal: [0, 0, 1]}
)";
// P22 and the eye, in the other order, P11, the wall and the grid gone, a new one added.
const char* kSome = R"(  - {name: P22, position: [0.50, 0.50, 0], normal: [0, 0, 1]}
  - {name: new, position: [0.3, 0.6, 0.2], normal: [0, 1, 0]}
  - {type: luminance, name: eye, position: [0.5, 0.5, 0.5], direction: [1, 0.2, -0.3]}
)";

std::map<std::string, DetectorResult> by_name(const SceneFile& f) {
  const RunResult r = testing::run(f, 2);
  std::map<std::string, DetectorResult> out;
  for (std::size_t k = 0; k < r.detectors.size(); ++k)
    out[f.scene.detectors[k].name] = r.detectors[k];
  return out;
}

TEST(DetectorIndependence, OtherDetectorsLeaveADetectorsResultUnchanged) {
  for (const char* estimator : {"local", "complete", "backward"}) {
    const auto all = by_name(load_scene_text(room(kAll, estimator), "all.yaml"));
    const auto some = by_name(load_scene_text(room(kSome, estimator), "some.yaml"));
    for (const char* name : {"P22", "eye"}) {
      if (std::string(estimator) == "local" && std::string(name) == "eye") continue;
      const DetectorResult &a = all.at(name), &b = some.at(name);
      EXPECT_GT(a.pol.mean, 0) << estimator << " " << name;
      EXPECT_EQ(a.pol.mean, b.pol.mean) << estimator << " " << name;
      EXPECT_EQ(a.pol.err, b.pol.err) << estimator << " " << name;
      EXPECT_EQ(a.scalar.mean, b.scalar.mean) << estimator << " " << name;
      EXPECT_EQ(a.diff.mean, b.diff.mean) << estimator << " " << name;
      EXPECT_EQ(a.diff.err, b.diff.err) << estimator << " " << name;
    }
  }
}

}  // namespace
}  // namespace stokeslux
