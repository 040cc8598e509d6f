#pragma once
// Triangle meshes (from OBJ files, io/obj_file.h), with a material per triangle. Triangles
// reflect on both sides; their normal follows the winding (b - a) x (c - a).

#include <array>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace stokeslux {

struct TriangleMesh {
  std::string name;  // the file it came from, for messages
  std::vector<Vec3> vertices;
  std::vector<std::array<unsigned, 3>> triangles;
  std::vector<int> materials;  // per triangle, index into Scene::materials
  std::vector<Vec3> normals;   // per triangle, unit
  // Its triangles as portals (scene/portals.h): -1 those of thin sheets, 0 none, 1 all.
  signed char portal = -1;

  // Edges used by exactly one triangle (vertices welded by position): a closed room has
  // none; a room with open edges may leak light (the run counts the rays that leave the
  // scene). Edges that meet another face's edge in the middle (T-junctions) count as open.
  std::size_t open_edges() const;
};

}  // namespace stokeslux
