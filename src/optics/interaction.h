#pragma once
// The one interaction step every estimator uses (MODEL.md eq. 4-5):
//   L_out = R_out * M(theta) * R_in * L_in
// rotate the incoming Stokes vector into the plane-of-incidence frame, apply the surface's
// Mueller matrix, and express the result in the outgoing frame.
//
// Frames: s = normalize(d_in x N) is perpendicular to the plane of incidence; the
// incoming frame is (s, d_in x s, d_in). The outgoing reference axis is
// normalize(d_out x N), perpendicular to the plane of (N, d_out); for the mirror direction
// of eq. 6 that is s itself, so specular Mueller matrices (optics/fresnel.h) apply as
// they are. When d_in or d_out is along N the plane is undefined and any axis serves; the
// code then keeps the ray's own reference axis so that no rotation is applied at all.

#include "core/stokes.h"

namespace stokeslux {

// The reference axis perpendicular to the plane of (d, n); `fallback` (projected) when d
// is parallel to n.
Vec3 plane_of_incidence_axis(const Vec3& d, const Vec3& n, const Vec3& fallback);

// m is the material's Mueller matrix in the plane-of-incidence frames (per unit incoming
// flux for a delta lobe, per steradian for a BRDF). The normal may face either side.
Stokes interact(const Stokes& in, const Vec3& normal, const Vec3& d_out, const Mueller& m);

// L0 of interact(...) alone, as a detector reads it: only row 0 of m is needed, and the
// frame rotation is skipped when that row ignores polarization (a depolarizing lobe).
double interact_intensity(const Stokes& in, const Vec3& normal, const Mueller& m);

// The scalar twin: the intensity factor of polarization-blind transport, the unpolarized
// reflectance M(0,0) (MODEL.md section 3, "without polarization").
inline double interact_scalar(double in, const Mueller& m) {
  return m(0, 0) * in;
}

}  // namespace stokeslux
