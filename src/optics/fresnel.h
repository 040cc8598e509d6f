#pragma once
// Fresnel reflection and transmission at a smooth interface (docs/physics.md, eq. 7-9).
// The index n is the relative one, n_t / n_i, of the medium the light enters over the one
// it comes from: for light from air into a medium of complex refractive index n' + i k
// (k >= 0 absorbs; k = 0 for dielectrics) simply that index; for light leaving glass into
// air 1 / 1.5, where beyond the critical angle the reflection is total and its s and p
// phases differ (the retardance of total internal reflection).
//
// Time convention: fields vary as exp(-i omega t), so an absorbing medium has k > 0 and
// L3 > 0 (core/stokes.h) is light whose field turns from x towards y, counter-clockwise
// for an observer facing the oncoming light.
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
// cos t_t) with sin t = n sin t_t. cos_incidence in [0, 1]. For a real n < 1 beyond the
// critical angle n cos t_t = i sqrt(sin^2 t - n^2) (the evanescent wave decays), |r| = 1.
FresnelAmplitudes fresnel_amplitudes(Complex n, double cos_incidence);

// Transmission into a dielectric of relative index eta (real): t_s = 2 cos_i / (cos_i +
// eta cos_t), t_p = 2 cos_i / (eta cos_i + cos_t) (docs/materials.md), with the p axes
// d x s on both sides. Power transmittances T_x = (eta cos_t / cos_i) |t_x|^2, so that
// R_x + T_x = 1. total: beyond the critical angle (nothing is transmitted).
struct FresnelTransmission {
  double ts = 0, tp = 0;
  double cos_t = 0;
  double factor = 0;  // eta cos_t / cos_i, the ratio of beam cross-sections and speeds
  bool total = false;

  double Ts() const { return factor * ts * ts; }
  double Tp() const { return factor * tp * tp; }
};
FresnelTransmission fresnel_transmission(double eta, double cos_incidence);

// The Mueller matrix of a Jones matrix diag(a_s, a_p) in the (s, p) frames times a power
// factor: the structure of eq. 7, with c + i s = factor a_s conj(a_p).
Mueller diagonal_jones_mueller(Complex a_s, Complex a_p, double factor);

// The transmission Mueller matrix in the plane-of-incidence frames (zero when total).
Mueller fresnel_transmission_mueller(const FresnelTransmission& t);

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
