#include "optics/material.h"

#include <cmath>
#include <numbers>

#include "core/sampling.h"

namespace stokeslux {

Material Material::lambert(double reflectance) {
  Material m;
  m.diffuse_reflectance = reflectance;
  return m;
}

Material Material::fresnel(Complex ior) {
  Material m;
  m.specular_fraction = 1;
  m.specular = SpecularModel::fresnel;
  m.ior = ior;
  return m;
}

Material Material::mirror(double reflectance) {
  Material m;
  m.specular_fraction = 1;
  m.specular = SpecularModel::mirror;
  m.specular_reflectance = reflectance;
  return m;
}

Material Material::mix(double specular_fraction, Complex ior, double diffuse_reflectance) {
  Material m = fresnel(ior);
  m.specular_fraction = specular_fraction;
  m.diffuse_reflectance = diffuse_reflectance;
  return m;
}

Material Material::mix_mirror(double specular_fraction, double specular_reflectance,
                              double diffuse_reflectance) {
  Material m = mirror(specular_reflectance);
  m.specular_fraction = specular_fraction;
  m.diffuse_reflectance = diffuse_reflectance;
  return m;
}

double Material::diffuse_brdf_scalar(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const {
  // Reflection only: the light must arrive from the side it leaves to.
  if (dot(d_in, n) * dot(d_out, n) >= 0) return 0;
  return (1 - specular_fraction) * diffuse_reflectance / std::numbers::pi;
}

Mueller Material::diffuse_brdf(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const {
  return depolarizer(diffuse_brdf_scalar(d_in, d_out, n));
}

double Material::diffuse_pdf(const Vec3& d_in, const Vec3& d_out, const Vec3& n) const {
  if (!has_diffuse() || dot(d_in, n) * dot(d_out, n) >= 0) return 0;
  const double a = specular == SpecularModel::none ? 0.0 : specular_fraction;
  return (1 - a) * std::fabs(dot(d_out, n)) / std::numbers::pi;
}

Mueller Material::specular_mueller(double cos_incidence) const {
  switch (specular) {
    case SpecularModel::fresnel:
      return fresnel_mueller(ior, std::fabs(cos_incidence));
    case SpecularModel::mirror:
      // A perfect conductor has r_s = -1, r_p = 1 at every angle (the n -> infinity limit
      // of optics/fresnel.h): polarization-neutral in world terms.
      return specular_reflectance * Mueller::diagonal(1, 1, -1, -1);
    case SpecularModel::none:
      break;
  }
  return Mueller::zero();
}

double Material::specular_scalar(double cos_incidence) const {
  switch (specular) {
    case SpecularModel::fresnel:
      return fresnel_amplitudes(ior, std::fabs(cos_incidence)).unpolarized();
    case SpecularModel::mirror:
      return specular_reflectance;
    case SpecularModel::none:
      break;
  }
  return 0;
}

MaterialSample Material::sample(const Vec3& d_in, const Vec3& n, double u_lobe, double u1,
                                double u2) const {
  MaterialSample out;
  const double cos_in = dot(d_in, n);
  // The side the light arrives on; reflected light leaves on that side.
  const Vec3 n_out = cos_in < 0 ? n : -n;
  const double a = specular == SpecularModel::none ? 0.0 : specular_fraction;
  if (u_lobe < a) {
    out.direction = reflect(d_in, n);
    out.weight = specular_mueller(cos_in);
    out.scalar_weight = out.weight(0, 0);
    out.delta = true;
  } else {
    out.direction = sample_cosine_hemisphere(n_out, u1, u2);
    out.weight = depolarizer(diffuse_reflectance);
    out.scalar_weight = diffuse_reflectance;
  }
  out.valid = out.scalar_weight > 0;
  return out;
}

}  // namespace stokeslux
