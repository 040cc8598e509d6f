#pragma once
// Rays and the record of where they hit.

#include <limits>

#include "core/vec3.h"
#include "optics/surface_frame.h"

namespace stokeslux {

struct Ray {
  Vec3 origin;
  Vec3 dir;  // unit
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Hit {
  double t = kInfinity;
  Vec3 point;
  Vec3 normal;         // unit geometric normal of the primitive's front side
  Vec3 tangent;        // unit, perpendicular to normal: the surface's own reference axis
  int primitive = -1;  // analytic primitive, or Scene::primitives.size() + global triangle
  bool front = true;   // the ray arrived on the front side (dot(dir, normal) < 0)
  // What was hit, filled by Scene::intersect for analytic primitives and triangles alike.
  int material = -1;  // -1: absorbs (material-less light bodies)
  int light = -1;     // the light whose body this is
  bool two_sided = true;

  bool found() const { return primitive >= 0; }
  SurfaceFrame surface() const { return {normal, tangent}; }
};

}  // namespace stokeslux
