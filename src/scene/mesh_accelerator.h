#pragma once
// Ray queries against triangle meshes through Embree 3 (a BVH in single precision). The
// analytic primitives stay exact in double precision beside it (scene/scene.h asks both).
// Triangles are numbered globally in mesh order; a query can skip the triangle a ray
// leaves, through an intersection-context filter, so no offset is needed.

#include <memory>
#include <vector>

#include "scene/mesh.h"
#include "scene/ray.h"

namespace stokeslux {

class MeshAccelerator {
 public:
  explicit MeshAccelerator(const std::vector<TriangleMesh>& meshes);
  ~MeshAccelerator();
  MeshAccelerator(const MeshAccelerator&) = delete;
  MeshAccelerator& operator=(const MeshAccelerator&) = delete;

  // Nearest triangle hit with t in (t_min, t_max), skipping global triangle `skip` (-1:
  // none). Returns false if none; else t, the mesh and the triangle within it.
  bool intersect(const Ray& ray, double t_min, double t_max, long skip, double& t, int& mesh,
                 unsigned& triangle) const;
  bool occluded(const Ray& ray, double t_min, double t_max, long skip) const;

  long global_index(int mesh, unsigned triangle) const { return offset_[mesh] + triangle; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<long> offset_;  // first global triangle of each mesh
};

}  // namespace stokeslux
