#include "core/stokes.h"

#include <cmath>

namespace stokeslux {

double Stokes::degree_of_polarization() const {
  if (L[0] <= 0) return 0;
  return std::sqrt(L[1] * L[1] + L[2] * L[2] + L[3] * L[3]) / L[0];
}

Mueller frame_rotation(const Frame& from, const Vec3& to_ref) {
  // cos phi and sin phi are the projections of the new axis on the old (x, y); the double
  // angles follow without trig.
  const double c = dot(to_ref, from.ref);
  const double s = dot(to_ref, from.y());
  const double norm2 = c * c + s * s;  // 1 for a unit to_ref perpendicular to dir
  return rotator_from_double_angle((c * c - s * s) / norm2, 2 * c * s / norm2);
}

Stokes Stokes::in_frame(const Vec3& new_ref) const {
  Stokes out;
  out.L = frame_rotation(frame, new_ref) * L;
  out.frame = {frame.dir, new_ref};
  return out;
}

}  // namespace stokeslux
