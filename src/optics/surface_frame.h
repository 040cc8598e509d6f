#pragma once
// The local frame of a surface point: its unit geometric normal n (the front side; light
// may arrive on either side) and a unit tangent perpendicular to it. Every lobe states its
// Mueller matrices in the frames that axis() gives (optics/interaction.h): for light
// travelling along d the reference axis is s = normalize(d x n), perpendicular to the
// plane of incidence; where d is along n (normal incidence) the plane is undefined and the
// tangent, projected, serves instead. The same axis() is used by the interaction step
// that rotates Stokes vectors and by the lobes that build matrices, so the two can never
// disagree, not even at normal incidence on a polarizer.

#include "core/frame.h"

namespace stokeslux {

// The reference axis perpendicular to the plane of (d, n); `fallback` (projected) when d
// is parallel to n.
inline Vec3 plane_of_incidence_axis(const Vec3& d, const Vec3& n, const Vec3& fallback) {
  const Vec3 s = cross(d, n);
  const double len2 = length_squared(s);
  // sin^2 of the angle between d and n; below this the cross product is mostly rounding.
  if (len2 > 1e-24) return s / std::sqrt(len2);
  return perpendicular_to(d, fallback);
}

struct SurfaceFrame {
  Vec3 n;        // unit geometric normal
  Vec3 tangent;  // unit, perpendicular to n

  // A frame whose tangent is derived from the normal alone (deterministic).
  static SurfaceFrame from_normal(const Vec3& n) {
    Vec3 t, b;
    orthonormal_basis(n, t, b);
    return {n, t};
  }

  Vec3 axis(const Vec3& d) const { return plane_of_incidence_axis(d, n, tangent); }
};

}  // namespace stokeslux
