#pragma once
// Rays and the record of where they hit.

#include <limits>

#include "core/vec3.h"

namespace stokeslux {

struct Ray {
  Vec3 origin;
  Vec3 dir;  // unit
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Hit {
  double t = kInfinity;
  Vec3 point;
  Vec3 normal;  // unit geometric normal of the primitive's front side
  int primitive = -1;
  bool front = true;  // the ray arrived on the front side (dot(dir, normal) < 0)

  bool found() const { return primitive >= 0; }
};

}  // namespace stokeslux
