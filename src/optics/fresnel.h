#pragma once
// Fresnel reflection at a smooth interface from vacuum/air (index 1) into a medium of
// complex refractive index n = n' + i k (k >= 0 absorbs; k = 0 for dielectrics), MODEL.md
// section 3, eq. 7-9.
//
// The Mueller matrix is expressed in the plane-of-incidence frames: reference axis
// s = perpendicular to the plane of incidence for both the incoming and the outgoing ray,
// y = d x s. In the paper's convention L1 > 0 then means polarized perpendicular to the
// plane of incidence.

#include <complex>

#include "core/mueller.h"

namespace stokeslux {

using Complex = std::complex<double>;

struct FresnelAmplitudes {
  Complex rs;  // perpendicular (s) amplitude coefficient
  Complex rp;  // parallel (p) amplitude coefficient

  double Rs() const { return std::norm(rs); }
  double Rp() const { return std::norm(rp); }
  double unpolarized() const { return 0.5 * (Rs() + Rp()); }
};

// r_s = (cos t - n cos t_t) / (cos t + n cos t_t), r_p = (n cos t - cos t_t) / (n cos t +
// cos t_t) with sin t = n sin t_t. cos_incidence in [0, 1].
FresnelAmplitudes fresnel_amplitudes(Complex n, double cos_incidence);

// eq. 7 with c + i s = r_s conj(r_p): the sign of c changes at the Brewster angle and
// s != 0 is the retardance of metals. The paper's c = sqrt(rho_perp rho_par) is wrong in
// sign below the Brewster angle (compare its own eq. 8).
Mueller fresnel_mueller(const FresnelAmplitudes& a);
inline Mueller fresnel_mueller(Complex n, double cos_incidence) {
  return fresnel_mueller(fresnel_amplitudes(n, cos_incidence));
}

// Brewster angle in radians: atan(n) for a dielectric; for an absorbing medium the
// "pseudo-Brewster" angle where R_p is smallest.
double brewster_angle(Complex n);

}  // namespace stokeslux
