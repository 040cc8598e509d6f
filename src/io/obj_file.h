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

// `material_of(usemtl_name, group_name)` returns the material index for a face, or -2 if
// neither name is mapped and there is no default (then loading fails with a message).
TriangleMesh read_obj(
    const std::string& path, const MeshTransform& transform,
    const std::function<int(const std::string&, const std::string&)>& material_of);

}  // namespace stokeslux
