#pragma once
// The scene's geometry as polygons, for pictures of it (`stokeslux check` and
// tools/plot_scene.py): every surface as a polygon of points in room coordinates (rects
// as 4 corners, discs and spheres' outlines as 32 points; at most kMaxTriangles mesh
// triangles, a sample of larger meshes), the lights' positions and the detectors' (grids
// as their outline).

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace stokeslux {

constexpr std::size_t kMaxTriangles = 200000;

nlohmann::ordered_json scene_geometry_json(const Scene& scene);

}  // namespace stokeslux
