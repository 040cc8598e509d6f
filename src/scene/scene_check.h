#pragma once
// What `stokeslux check` says of a scene before any run: its extent and counts, and the
// detectors that will not measure what their author meant (inside an object, or with a
// surface right in front of them). The lights' own check is blocked_fraction
// (scene/light_report.h).

#include <string>
#include <vector>

#include "scene/scene.h"

namespace stokeslux {

struct SceneSummary {
  bool bounded = false;
  Vec3 lo, hi;               // surface_bounds
  std::size_t surfaces = 0;  // analytic surfaces (lights' bodies left out)
  std::size_t meshes = 0, triangles = 0, open_edges = 0;
  std::size_t lights = 0, detectors = 0, grids = 0, grid_points = 0;
};

SceneSummary summarize(const Scene& scene);

// One message per detector that is inside an object (more than half of the rays cast from
// it in every direction first meet the back of a one-sided surface) or has a surface
// closer than 1 mm in front of it (on the side its normal faces: a detector lying on the
// floor and facing up is fine).
std::vector<std::string> detector_warnings(const Scene& scene);

}  // namespace stokeslux
