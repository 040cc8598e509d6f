#pragma once
// Wavefront OBJ meshes through tinyobjloader. Faces are triangulated; each face takes the
// material mapped to its usemtl name or its group/object name (`materials`), else the
// default. A transform scales, rotates (degrees about x, y, z in that order) and
// translates the vertices. Bad files (unreadable, syntax errors, face indices out of
// range, no faces) throw InputError naming the file and, where there is one, the line.

#include <functional>
#include <string>

#include "io/input_error.h"

#include "core/rotation.h"
#include "scene/mesh.h"

namespace stokeslux {

struct MeshTransform {
  Vec3 scale{1, 1, 1};
  Rotation rotate;
  Vec3 translate;
};

// A material of the OBJ's MTL file, as it states it (materials: from_mtl builds a
// material from it: io/mtl_material.h).
struct MtlMaterial {
  std::string name;
  double kd[3] = {0, 0, 0}, ks[3] = {0, 0, 0};  // diffuse and specular colour
  double ns = 0;                                // specular exponent (Phong)
  double ni = 1;                                // index of refraction
  double d = 1;                                 // dissolve: 1 opaque (Tr = 1 - d)
};

// At most this many triangles in all the meshes of a scene (a few GB of mesh and
// accelerator): more is a mistake, refused before it is allocated.
constexpr long kMaxSceneTriangles = 20'000'000;

// `material_of(usemtl_name, group_name, mtl)` returns the material index for a face, or -2
// if neither name is mapped and there is no default (then loading fails with a message);
// mtl is the face's MTL material, null without one. `most_triangles`: what the scene's
// limit leaves for this file (faces count as the triangles they make).
TriangleMesh read_obj(const std::string& path, const MeshTransform& transform,
                      const std::function<int(const std::string&, const std::string&,
                                              const MtlMaterial*)>& material_of,
                      long most_triangles = kMaxSceneTriangles);

}  // namespace stokeslux
