#include "io/mtl_material.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace stokeslux {

namespace {

double luminance(const double c[3]) {
  return std::clamp(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2], 0.0, 1.0);
}

}  // namespace

Material material_from_mtl(const MtlMaterial& m, std::string& description) {
  const double ior = m.ni > 1 ? m.ni : 1.5;
  if (m.d < 1) {
    description = fmt::format("thin_dielectric ior {:g} (d {:g})", ior, m.d);
    return Material::thin_dielectric(ior, 0);
  }
  const double kd = luminance(m.kd);
  if (luminance(m.ks) > 0) {
    const double roughness = std::clamp(std::sqrt(2 / (std::max(m.ns, 0.0) + 2)), 0.0, 1.0);
    description = fmt::format("coated_diffuse ior {:g} roughness {:.3g} diffuse_reflectance {:.3g}",
                              ior, roughness, kd);
    return Material::coated_diffuse(ior, roughness, kd);
  }
  description = fmt::format("lambert reflectance {:.3g}", kd);
  return Material::lambert(kd);
}

}  // namespace stokeslux
