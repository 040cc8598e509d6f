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

double interact_intensity(const Stokes& in, const Vec3& normal, const Mueller& m) {
  if (m(0, 1) == 0 && m(0, 2) == 0 && m(0, 3) == 0) return m(0, 0) * in.L[0];
  const Stokes local = in.in_frame(plane_of_incidence_axis(in.frame.dir, normal, in.frame.ref));
  return m(0, 0) * local.L[0] + m(0, 1) * local.L[1] + m(0, 2) * local.L[2] + m(0, 3) * local.L[3];
}

}  // namespace stokeslux
