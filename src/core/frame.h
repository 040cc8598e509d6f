#pragma once
// The reference frame of a Stokes vector (docs/physics.md): the propagation direction
// d and a unit reference axis x perpendicular to it. The frame (x, y, d) is right-handed,
// so y = d x x. L1 > 0 means more light polarized along x than along y.

#include "core/vec3.h"

namespace stokeslux {

struct Frame {
  Vec3 dir;  // unit propagation direction d
  Vec3 ref;  // unit reference axis x, perpendicular to dir

  Vec3 y() const { return cross(dir, ref); }
};

// A unit vector perpendicular to unit d, as close as possible to `hint`; any perpendicular
// when the hint is (nearly) parallel to d.
Vec3 perpendicular_to(const Vec3& d, const Vec3& hint);

// A frame along unit d whose reference axis is the projection of `hint`.
inline Frame make_frame(const Vec3& d, const Vec3& hint) {
  return {d, perpendicular_to(d, hint)};
}

// Angle phi by which `from.ref` must be turned about the common direction to reach `to_ref`,
// counter-clockwise looking back along d (from x towards y), as R(phi) of eq. 2-3 expects.
double rotation_angle(const Frame& from, const Vec3& to_ref);

}  // namespace stokeslux
