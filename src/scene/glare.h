#pragma once
// Discomfort glare: the Unified Glare Rating of CIE 117 (1995) for an observer,
//   UGR = 8 log10( 0.25 / L_b * sum_i L_i^2 omega_i / p_i^2 ),
// over the luminaires i the observer sees in front of it: L_i the luminance of the
// luminaire towards the eye (cd/m^2: its intensity over its projected luminous area, an
// area light's radiance), omega_i the solid angle of that area at the eye, p_i Guth's
// position index, and L_b the background luminance, the indirect illuminance at the eye
// (on the plane facing the view) over pi. The sum is geometry and photometry, exact; L_b
// comes from the transport, and with it the rating's error (run/runner.cpp).

#include <vector>

#include "scene/scene.h"

namespace stokeslux {

// Guth's position index (the Luckiesh-Guth fit, as in the IES handbook and Radiance's
// glare tools): sigma the angle between the line of sight and the direction to the source,
// tau the angle between the vertical and the plane through both (degrees):
//   ln p = (35.2 - 0.31889 tau - 1.22 exp(-2 tau / 9)) 1e-3 sigma
//        + (21 + 0.26667 tau - 0.002963 tau^2) 1e-5 sigma^2.
double guth_position_index(double sigma_deg, double tau_deg);

// sigma and tau (degrees) of unit direction `to_source` for an eye looking along unit
// `view` with vertical `up` (any vector not parallel to the view). A source below the line
// of sight gets the tau of its mirror image above it (Guth measured sources above).
void view_angles(const Vec3& to_source, const Vec3& view, const Vec3& up, double& sigma_deg,
                 double& tau_deg);

struct GlareSource {
  int light = 0;
  // counted: in front of the eye, visible, emitting towards it; the others add nothing.
  // daylight: a light at infinity (sky, sun), which the rating (of luminaires) leaves out.
  enum class Seen { counted, behind_eye, hidden, dark, daylight } seen = Seen::counted;
  double distance = 0;        // m, eye to the light's centre
  double sigma = 0, tau = 0;  // degrees (view_angles)
  double luminance = 0;       // cd/m^2 towards the eye, through any thin sheets
  double solid_angle = 0;     // sr
  double position_index = 1;  // Guth's p
  double term = 0;            // L^2 omega / p^2
};

struct GlareView {
  std::vector<GlareSource> sources;  // one per light, in the scene's order
  double sum = 0;                    // of the counted sources' terms
  // Counted sources outside the solid angles CIE 117 validated the formula for
  // (3e-4 to 0.1 sr): the rating is an extrapolation for them.
  int outside_validity = 0;
};

// What observer `o` sees of every light. Point-like lights need a luminous opening
// (Light::opening); one without scores as `dark`.
GlareView glare_view(const Scene& scene, const GlareObserver& o);

// The rating from the sum and the background luminance; NaN where either is not positive
// (nothing glares, or no indirect light reached the eye).
double unified_glare_rating(double sum, double background_luminance);

constexpr double kUgrMinSolidAngle = 3e-4, kUgrMaxSolidAngle = 0.1;

}  // namespace stokeslux
