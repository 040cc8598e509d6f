#pragma once
// Surface materials (DESIGN.md names): `lambert`, `fresnel`, `mix`, `mirror`. Every material
// is a mixture (eq. 21) of at most two lobes,
//   rho = a * rho_specular + (1 - a) * rho_D,
// a diffuse Lambertian lobe (an ideal depolarizer, BRDF rho_D / pi) and a delta lobe in
// the mirror direction of eq. 6 (Fresnel reflection, or a polarization-neutral mirror of
// constant reflectance). lambert is a = 0, fresnel and mirror are a = 1.
//
// One value type rather than a class hierarchy: estimators query materials at every
// collision, and a flat struct costs no indirect call and no allocation.

#include <complex>

#include "core/mueller.h"
#include "core/vec3.h"
#include "optics/fresnel.h"

namespace stokeslux {

enum class SpecularModel {
  none,     // no delta lobe
  fresnel,  // Fresnel reflection off index `ior` (eq. 7)
  mirror,   // constant reflectance, the Mueller matrix of a perfect conductor times it
};

// The outcome of sampling a material: the outgoing direction, and the weight of the
// sampled lobe divided by its probability (Mueller matrix in the plane-of-incidence frames
// of optics/interaction.h, and its scalar twin).
struct MaterialSample {
  Vec3 direction;
  Mueller weight;
  double scalar_weight = 0;
  bool delta = false;
  bool valid = false;  // false: the history ends here (no lobe, or absorbed)
};

struct Material {
  double specular_fraction = 0;    // a of eq. 21
  double diffuse_reflectance = 0;  // rho_D of the Lambertian lobe
  SpecularModel specular = SpecularModel::none;
  Complex ior{1.5, 0};              // for SpecularModel::fresnel
  double specular_reflectance = 1;  // for SpecularModel::mirror

  static Material lambert(double reflectance);
  static Material fresnel(Complex ior);
  static Material mirror(double reflectance);
  // eq. 21 with a Fresnel specular lobe (the paper's surfaces).
  static Material mix(double specular_fraction, Complex ior, double diffuse_reflectance);
  // eq. 21 with a constant-reflectance mirror lobe.
  static Material mix_mirror(double specular_fraction, double specular_reflectance,
                             double diffuse_reflectance);

  bool has_delta() const { return specular != SpecularModel::none && specular_fraction > 0; }
  bool has_diffuse() const { return specular_fraction < 1 && diffuse_reflectance > 0; }

  // The non-delta part as a BRDF (per steradian) for light arriving along d_in and leaving
  // along d_out at a surface of normal n (either side): (1 - a) rho_D / pi times the ideal
  // depolarizer, zero for transmission. This is the kernel of the local estimate (eq. 20,
  // MODEL.md section 5 note 2: expected-value scoring whatever lobe is sampled next).
  Mueller diffuse_brdf(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const;
  double diffuse_brdf_scalar(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const;

  // Solid-angle density with which sample() produces the non-delta direction d_out for
  // light arriving along d_in: (1 - a) |cos| / pi on the reflected side (for MIS).
  double diffuse_pdf(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const;

  // The delta lobe's own Mueller matrix (without the factor a) for incidence cosine
  // |cos theta|: what one specular reflection does, in the plane-of-incidence frames.
  Mueller specular_mueller(double cos_incidence) const;
  // Its scalar twin, the unpolarized reflectance (rho_perp + rho_par) / 2.
  double specular_scalar(double cos_incidence) const;

  // Picks a lobe with probability a (delta) or 1 - a (diffuse, cosine-weighted), then a
  // direction. u_lobe, u1, u2 uniform in [0, 1). The weight of the sampled lobe is its own
  // weight (MODEL.md section 5 note 3): the specular Mueller matrix, or rho_D.
  MaterialSample sample(const Vec3& d_in, const Vec3& n, double u_lobe, double u1, double u2) const;
};

}  // namespace stokeslux
