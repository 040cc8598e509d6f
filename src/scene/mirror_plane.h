#pragma once
// The planar specular surfaces that mirror-image connections reflect lights in
// (transport/backward_walk.h): an analytic rect or disc with a delta reflection lobe, or all
// mesh triangles of one material that lie in one plane, however many, so that a glossy
// floor of 10^4 triangles is one plane to the connections. Which triangle a point of the
// plane lies in is found through a uniform grid over the plane.

#include <array>
#include <vector>

#include "scene/mesh.h"
#include "scene/shapes.h"

namespace stokeslux {

struct MirrorPlane {
  int primitive = -1;  // an analytic primitive (as in Hit::primitive), or -1: triangles
  int material = -1;
  Vec3 point, normal;       // a point of the plane and its unit normal
  bool front_only = false;  // the back absorbs (a closed shape's face, not transmitting)

  // Triangles in the plane: global Hit::primitive ids and corners in plane coordinates.
  std::vector<int> triangle_ids;
  std::vector<std::array<double, 6>> corners;
  Vec3 axis_u, axis_v;  // in-plane axes
  double u0 = 0, v0 = 0, cell = 1;
  int nu = 0, nv = 0;
  std::vector<std::vector<int>> cells;  // per grid cell, indices into triangle_ids

  // Fills the grid once the triangles are in.
  void index_triangles();
  // The id of the triangle containing plane point p (within a rounding tolerance), -1 if none.
  int triangle_at(const Vec3& p) const;
};

// The mirror planes of a scene: every planar primitive and every mesh triangle whose
// material has a delta reflection lobe, coplanar triangles of one material grouped.
std::vector<MirrorPlane> build_mirror_planes(const std::vector<Primitive>& primitives,
                                             const std::vector<TriangleMesh>& meshes,
                                             const std::vector<bool>& specular,
                                             const std::vector<bool>& transmits);

}  // namespace stokeslux
