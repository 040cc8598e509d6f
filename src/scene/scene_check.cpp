#include "scene/scene_check.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace stokeslux {

namespace {

constexpr int kDirections = 256;

// Directions spread evenly over the sphere (a Fibonacci lattice).
Vec3 direction(int i) {
  const double z = 1 - (2.0 * i + 1) / kDirections;
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  const double phi = i * std::numbers::pi * (3 - std::sqrt(5.0));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

SceneSummary summarize(const Scene& scene) {
  SceneSummary s;
  s.bounded = surface_bounds(scene, s.lo, s.hi);
  for (const Primitive& p : scene.primitives)
    s.surfaces += p.light < 0;
  s.meshes = scene.meshes.size();
  for (const TriangleMesh& m : scene.meshes) {
    s.triangles += m.triangles.size();
    s.open_edges += m.open_edges();
  }
  s.lights = scene.lights.size();
  s.grids = scene.grids.size();
  for (const DetectorGrid& g : scene.grids)
    s.grid_points += static_cast<std::size_t>(g.nx) * g.ny;
  s.detectors = scene.detectors.size() - s.grid_points;
  return s;
}

std::vector<std::string> detector_warnings(const Scene& scene) {
  std::vector<std::string> out;
  std::size_t grid_inside = 0, grid_close = 0;
  std::string first_grid;
  const std::vector<int> grid_of = grid_of_detectors(scene);
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    const PointDetector& d = scene.detectors[k];
    int back = 0, hits = 0;
    double nearest = kInfinity;
    for (int i = 0; i < kDirections; ++i) {
      const Vec3 w = direction(i);
      const Hit h = scene.intersect({d.position, w}, -1);
      if (!h.found()) continue;
      ++hits;
      if (!h.front && !h.two_sided && (h.material < 0 || !scene.materials[h.material].transmits()))
        ++back;
      if (dot(w, d.normal) > 0) nearest = std::min(nearest, h.t);
    }
    const bool inside = 2 * back > kDirections;
    const bool close = nearest < 1e-3;
    if (!inside && !close) continue;
    if (grid_of[k] >= 0) {
      grid_inside += inside;
      grid_close += close;
      if (first_grid.empty()) first_grid = d.name;
      continue;
    }
    out.push_back(inside ? fmt::format("detector {} is inside an object ({} of {} rays from it "
                                       "meet the back of a surface first)",
                                       d.name, back, kDirections)
                         : fmt::format("detector {} has a surface {:.2g} mm in front of it: it "
                                       "measures the light of a crevice",
                                       d.name, 1e3 * nearest));
  }
  if (grid_inside + grid_close)
    out.push_back(
        fmt::format("{} grid points are inside an object and {} have a surface within "
                    "1 mm in front of them (first: {})",
                    grid_inside, grid_close, first_grid));
  return out;
}

}  // namespace stokeslux
