#include "core/stokes.h"

#include <cmath>

namespace stokeslux {

double Stokes::degree_of_polarization() const {
  if (L[0] <= 0) return 0;
  return std::sqrt(L[1] * L[1] + L[2] * L[2] + L[3] * L[3]) / L[0];
}

Stokes Stokes::in_frame(const Vec3& new_ref) const {
  // cos phi and sin phi are the projections of the new axis on the old (x, y); the double
  // angles follow without trig.
  const double c = dot(new_ref, frame.ref);
  const double s = dot(new_ref, frame.y());
  const double norm2 = c * c + s * s;  // 1 for a unit new_ref perpendicular to dir
  const double cos2 = (c * c - s * s) / norm2;
  const double sin2 = 2 * c * s / norm2;
  Stokes out;
  out.L = rotator_from_double_angle(cos2, sin2) * L;
  out.frame = {frame.dir, new_ref};
  return out;
}

}  // namespace stokeslux
