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

// Where a detector stands, from `rays` rays cast from it evenly over the sphere: how many
// first meet the back of a one-sided surface that does not transmit, the nearest surface
// on the side its normal faces, and the surface straight along its normal (0 where the
// detector lies on a one-sided surface facing the way of its normal: it sees the back).
struct Placement {
  int rays = 0, back = 0;
  double nearest_in_front = 1e300;  // m
  double along_normal = 1e300;      // m
  // Inside an object: more than half of the rays meet the back of a surface first.
  bool inside() const { return 2 * back > rays; }
};
Placement place_detector(const Scene& scene, const PointDetector& d, int rays = 256);

// A grid point that cannot measure what its grid is for: inside an object, or facing into
// a surface closer than kFacingGap along its normal (a work plane passing just under a desk
// top). The scene's loader leaves such points out of their grid's metrics.
inline constexpr double kFacingGap = 5e-3;  // m
// rays: about the point (grid_check_rays()); empty_room: inside_an_empty_room(scene).
bool grid_point_blocked(const Scene& scene, const PointDetector& d, int rays, bool empty_room);
// How many rays about each point a grid of `points` gets.
int grid_check_rays(std::size_t points);
// Whether the scene is an empty convex room whose surfaces all face into it (or are
// two-sided): no point in its box is inside an object.
bool inside_an_empty_room(const Scene& scene);

// One message per detector (grid points aside: the loader reports those) that is inside an
// object or has a surface closer than 1 mm in front of it (on the side its normal faces: a
// detector lying on the floor and facing up is fine).
std::vector<std::string> detector_warnings(const Scene& scene);

}  // namespace stokeslux
