#pragma once
// A Stokes vector with the frame it is expressed in (docs/physics.md). Components are
// in photometric units (luminance, flux or illuminance, whatever the owner tallies); L0 is
// the intensity and the only frame-independent component. L3's sign convention: in terms
// of the complex field components along (x, y), L3 = 2 Im(conj(E_x) E_y); with it the
// Fresnel matrix of eq. 7 with c + i s = r_s conj(r_p) is the one that propagates the field.

#include "core/frame.h"
#include "core/mueller.h"

namespace stokeslux {

struct Stokes {
  StokesVector L{};
  Frame frame;

  double intensity() const { return L[0]; }
  // Degree of polarization sqrt(L1^2 + L2^2 + L3^2) / L0; 0 for zero intensity.
  double degree_of_polarization() const;

  // The same light described with reference axis `new_ref` (perpendicular to frame.dir):
  // L_new = R(phi) L (eq. 2-3), phi the angle from frame.ref to new_ref. L0 never changes.
  Stokes in_frame(const Vec3& new_ref) const;
};

// R(phi) of eq. 2-3 for turning the reference axis of `from` into `to_ref` (a unit vector
// perpendicular to from.dir): components in `from` times this are components in the new
// frame. Computed from projections, without trig.
Mueller frame_rotation(const Frame& from, const Vec3& to_ref);

inline Stokes unpolarized(double intensity, const Frame& frame) {
  return {{intensity, 0, 0, 0}, frame};
}

}  // namespace stokeslux
