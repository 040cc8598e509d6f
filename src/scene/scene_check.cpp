#include "scene/scene_check.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace stokeslux {

namespace {

// n directions spread evenly over the sphere (a Fibonacci lattice).
Vec3 direction(int i, int n) {
  const double z = 1 - (2.0 * i + 1) / n;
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

Placement place_detector(const Scene& scene, const PointDetector& d, int rays) {
  Placement p;
  p.rays = rays;
  for (int i = 0; i < rays; ++i) {
    const Vec3 w = direction(i, rays);
    const Hit h = scene.intersect({d.position, w}, -1);
    if (!h.found()) continue;
    if (!h.front && !h.two_sided && (h.material < 0 || !scene.materials[h.material].transmits()))
      ++p.back;
    if (dot(w, d.normal) > 0) p.nearest_in_front = std::min(p.nearest_in_front, h.t);
  }
  // Along the normal, from just behind the point: a point lying on a one-sided surface whose
  // front faces the way its normal does measures the light of the surface's back (a grid on
  // a wall facing into the wall) and is 0 from it; a two-sided surface it lies on, or a
  // one-sided one it lies on the front of (a floor), is the surface it measures on, and the
  // look goes on from just in front of it.
  constexpr double kOn = 1e-6;  // m
  const Hit behind = scene.intersect({d.position - kOn * d.normal, d.normal}, -1);
  if (behind.found() && behind.t < 2 * kOn) {
    if (!behind.two_sided && behind.front) {
      p.along_normal = 0;
    } else {
      const Hit ahead = scene.intersect({d.position + kOn * d.normal, d.normal}, -1);
      if (ahead.found()) p.along_normal = ahead.t + kOn;
    }
  } else if (behind.found()) {
    p.along_normal = behind.t - kOn;
  }
  return p;
}

bool inside_an_empty_room(const Scene& scene) {
  if (!scene.empty_convex_room()) return false;
  // Every surface planar and facing into the box (or two-sided): inside it nothing is
  // the back of a surface.
  const Vec3 centre = 0.5 * (scene.scene_lo + scene.scene_hi);
  for (const Primitive& p : scene.primitives)
    if (!p.planar() || (!p.two_sided && dot(centre - p.center, p.normal) <= 0)) return false;
  return true;
}

int grid_check_rays(std::size_t points) {
  // 64 rays, fewer for grids of more than 62,500 points (at least 4: an object a point is
  // inside of meets nearly all of them), so that a grid of a million points is checked in
  // about the time of 250,000 (a fuzzed scene of half a million took 33 s with sanitizers).
  if (points <= 62'500) return 64;
  return std::max(4, static_cast<int>(4'000'000 / points));
}

bool grid_point_blocked(const Scene& scene, const PointDetector& d, int rays, bool empty_room) {
  // In an empty room, a point within its box is inside no object: only the look along the
  // normal is left (no ray about it needed).
  if (empty_room && scene.in_scene_box(d.position)) rays = 0;
  const Placement p = place_detector(scene, d, rays);
  return p.inside() || p.along_normal < kFacingGap;
}

std::vector<std::string> detector_warnings(const Scene& scene) {
  std::vector<std::string> out;
  const std::vector<int> grid_of = grid_of_detectors(scene);
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    if (grid_of[k] >= 0) continue;
    const PointDetector& d = scene.detectors[k];
    const Placement p = place_detector(scene, d);
    if (p.inside())
      out.push_back(
          fmt::format("detector {} is inside an object ({} of {} rays from it meet "
                      "the back of a surface first)",
                      d.name, p.back, p.rays));
    else if (p.nearest_in_front < 1e-3)
      out.push_back(
          fmt::format("detector {} has a surface {:.2g} mm in front of it: it measures "
                      "the light of a crevice",
                      d.name, 1e3 * p.nearest_in_front));
  }
  return out;
}

}  // namespace stokeslux
