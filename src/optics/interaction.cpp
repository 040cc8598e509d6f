#include "optics/interaction.h"

namespace stokeslux {

Vec3 plane_of_incidence_axis(const Vec3& d, const Vec3& n, const Vec3& fallback) {
  const Vec3 s = cross(d, n);
  const double len2 = length_squared(s);
  // sin^2 of the angle between d and n; below this the cross product is mostly rounding.
  if (len2 > 1e-24) return s / std::sqrt(len2);
  return perpendicular_to(d, fallback);
}

Stokes interact(const Stokes& in, const Vec3& normal, const Vec3& d_out, const Mueller& m) {
  const Vec3 s = plane_of_incidence_axis(in.frame.dir, normal, in.frame.ref);
  const Stokes local = in.in_frame(s);
  Stokes out;
  out.L = m * local.L;
  out.frame = {d_out, plane_of_incidence_axis(d_out, normal, s)};
  return out;
}

}  // namespace stokeslux
