#include "optics/material.h"

#include <cmath>
#include <numbers>

#include "core/sampling.h"

namespace stokeslux {

void Material::add(const Lobe& lobe, double w) {
  lobes[count] = lobe;
  share[count] = w;
  ++count;
  refresh();
}

void Material::refresh() {
  Summary& m = summary_;
  m = Summary{};
  for (int k = 0; k < count; ++k) {
    m.lobe_flags[k] = std::visit([](const auto& l) { return l.flags(); }, lobes[k]);
    if (share[k] > 0) m.flags |= m.lobe_flags[k];
  }
  m.delta = has_flag_where(kDelta, 0);
  m.delta_reflection = has_flag_where(kDelta | kReflection, 0);
  m.nondelta = has_flag_where(0, kDelta);
  m.null = has_flag_where(kNull, 0);
  m.refraction = has_flag_where(kTransmission | kDelta, 0);
  for (int k = 0; k < count; ++k) {
    if (share[k] <= 0 || m.lobe_flags[k] & kDelta) continue;
    if (const auto* l = std::get_if<LambertLobe>(&lobes[k])) {
      m.brdf_lambert += share[k] * l->rho / std::numbers::pi;
      m.lambert_share += share[k];
    } else
      m.lambertian_only = false;
  }
}

Material Material::lambert(double reflectance) {
  Material m;
  LambertLobe l;
  l.rho = reflectance;
  m.add(l, 1);
  return m;
}

Material Material::fresnel(Complex ior) {
  Material m;
  SpecularLobe s;
  s.ior = ior;
  m.add(s, 1);
  return m;
}

Material Material::mirror(double reflectance) {
  Material m;
  SpecularLobe s;
  s.model = SpecularLobe::Model::mirror;
  s.reflectance = reflectance;
  m.add(s, 1);
  return m;
}

Material Material::mix(double specular_fraction, Complex ior, double diffuse_reflectance,
                       double roughness) {
  Material m;
  if (roughness >= kSmoothRoughness) {
    GgxLobe g;
    g.ior = ior;
    g.alpha = roughness;
    m.add(g, specular_fraction);
  } else {
    SpecularLobe s;
    s.ior = ior;
    m.add(s, specular_fraction);
  }
  LambertLobe l;
  l.rho = diffuse_reflectance;
  m.add(l, 1 - specular_fraction);
  return m;
}

Material Material::mix_mirror(double specular_fraction, double specular_reflectance,
                              double diffuse_reflectance) {
  Material m = mirror(specular_reflectance);
  m.share[0] = specular_fraction;
  m.refresh();
  LambertLobe l;
  l.rho = diffuse_reflectance;
  m.add(l, 1 - specular_fraction);
  return m;
}

template <class L>
Material Material::reflect_and_transmit(L lobe) {
  Material m;
  m.adaptive = true;
  lobe.transmission = false;
  m.add(lobe, 1);
  lobe.transmission = true;
  m.add(lobe, 1);
  return m;
}

Material Material::dielectric(double ior, double ior_outside) {
  DielectricLobe d;
  d.inside = ior;
  d.outside = ior_outside;
  return reflect_and_transmit(d);
}

Material Material::thin_dielectric(double ior, double absorptance) {
  ThinDielectricLobe t;
  t.ior = ior;
  t.absorptance = absorptance;
  return reflect_and_transmit(t);
}

Material Material::polarizer(const Vec3& axis, double transmittance, double extinction) {
  Material m;
  SheetLobe s;
  s.axis = axis;
  s.transmittance = transmittance;
  s.extinction = extinction;
  m.add(s, 1);
  return m;
}

Material Material::retarder(const Vec3& axis, double retardance_radians) {
  Material m;
  SheetLobe s;
  s.kind = SheetLobe::Kind::retarder;
  s.axis = axis;
  s.retardance = retardance_radians;
  m.add(s, 1);
  return m;
}

Material Material::rough_fresnel(Complex ior, double roughness) {
  if (roughness < kSmoothRoughness) return fresnel(ior);
  Material m;
  GgxLobe g;
  g.ior = ior;
  g.alpha = roughness;
  m.add(g, 1);
  return m;
}

Material Material::coated_diffuse(double ior, double roughness, double diffuse_reflectance) {
  Material m = rough_fresnel(ior, roughness);
  m.adaptive = true;
  m.add(CoatedBaseLobe::make(ior, diffuse_reflectance), 1);
  return m;
}

bool Material::has_flag_where(unsigned all_of, unsigned none_of) const {
  for (int k = 0; k < count; ++k) {
    const unsigned f = lobe_flags(k);
    if (share[k] > 0 && (f & all_of) == all_of && !(f & none_of) && !(all_of & kDelta && f & kNull))
      return true;
  }
  return false;
}

LobeValue Material::eval(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) const {
  if (summary_.lambertian_only) {
    const double f = same_side(sf, d_in, d_out) ? summary_.brdf_lambert : 0.0;
    return {depolarizer(f), f};
  }
  LobeValue sum;
  for (int k = 0; k < count; ++k) {
    if (share[k] <= 0 || lobe_flags(k) & kDelta) continue;
    const LobeValue v =
        std::visit([&](const auto& l) { return l.eval(sf, d_in, d_out); }, lobes[k]);
    sum.m = sum.m + share[k] * v.m;
    sum.scalar += share[k] * v.scalar;
  }
  return sum;
}

std::array<double, Material::kMaxLobes> Material::choices(const SurfaceFrame& sf,
                                                          const Vec3& dir) const {
  std::array<double, kMaxLobes> p{};
  if (!adaptive) {
    for (int k = 0; k < count; ++k)
      p[k] = share[k];
    return p;
  }
  double total = 0;
  for (int k = 0; k < count; ++k) {
    p[k] = share[k] * std::visit([&](const auto& l) { return l.hint(sf, dir); }, lobes[k]);
    total += p[k];
  }
  for (int k = 0; k < count; ++k)
    p[k] = total > 0 ? p[k] / total : 0;
  return p;
}

double Material::pdf(const SurfaceFrame& sf, const Vec3& dir, const Vec3& next) const {
  if (summary_.lambertian_only && !adaptive) {
    if (!same_side(sf, dir, next)) return 0;
    return summary_.lambert_share * std::fabs(dot(next, sf.n)) / std::numbers::pi;
  }
  const std::array<double, kMaxLobes> c = choices(sf, dir);
  double p = 0;
  for (int k = 0; k < count; ++k) {
    if (share[k] <= 0 || lobe_flags(k) & kDelta || c[k] <= 0) continue;
    p += c[k] * std::visit([&](const auto& l) { return l.pdf(sf, dir, next); }, lobes[k]);
  }
  return p;
}

BxdfSample Material::sample_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1,
                                 double u2, TransportMode mode) const {
  BxdfSample out;
  out.lobe = k;
  out.flags = summary_.lobe_flags[k];
  // The paper's two lobes first, without the visit: they are most of every scene's work.
  if (const auto* l = std::get_if<LambertLobe>(&lobes[k])) {
    const Vec3 n_out = dot(dir, sf.n) < 0 ? sf.n : -sf.n;
    out.direction = sample_cosine_hemisphere(n_out, u1, u2);
    out.weight = depolarizer(l->rho);
    out.scalar_weight = l->rho;
    return out;
  }
  if (const auto* l = std::get_if<SpecularLobe>(&lobes[k]);
      l && l->model == SpecularLobe::Model::fresnel) {
    out.direction = reflect(dir, sf.n);
    const FresnelAmplitudes a = fresnel_amplitudes(l->ior, std::fabs(dot(dir, sf.n)));
    out.weight = fresnel_mueller(a);
    out.scalar_weight = a.unpolarized();
    return out;
  }
  sample_other_lobe(k, sf, dir, u1, u2, mode, out);
  return out;
}

BxdfSample Material::forced_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1,
                                 double u2, TransportMode mode) const {
  BxdfSample out = sample_lobe(k, sf, dir, u1, u2, mode);
  out.weight = share[k] * out.weight;
  out.scalar_weight = share[k] * out.scalar_weight;
  out.valid = out.scalar_weight > 0;
  return out;
}

void Material::sample_other_lobe(int k, const SurfaceFrame& sf, const Vec3& dir, double u1,
                                 double u2, TransportMode mode, BxdfSample& out) const {
  out.weight = Mueller::zero();
  std::visit(
      [&](const auto& l) {
        if (out.flags & kDelta) {
          if (!l.delta_direction(sf, dir, out.direction)) return;
          const LobeValue v =
              l.delta_value(sf, mode == TransportMode::flux ? dir : -out.direction, mode);
          out.weight = v.m;
          out.scalar_weight = v.scalar;
        } else {
          const LobeDraw d = l.sample(sf, dir, u1, u2, mode);
          if (!d.valid) return;
          out.direction = d.next;
          out.weight = d.weight;
          out.scalar_weight = d.scalar;
        }
      },
      lobes[k]);
}

BxdfSample Material::sample(const SurfaceFrame& sf, const Vec3& dir, double u_lobe, double u1,
                            double u2, TransportMode mode) const {
  // The lobe: cumulative choice probabilities (a mixture's shares, or share x hint).
  // A mixture chooses by its shares; only layered materials need the hints.
  const std::array<double, kMaxLobes> c = adaptive ? choices(sf, dir) : share;
  int k = count - 1;
  double p = 0;
  for (int j = 0; j < count; ++j) {
    p = c[j];
    if (u_lobe < p) {
      k = j;
      break;
    }
    u_lobe -= p;
    if (j == count - 1) p = 0;  // the choices did not add up to 1: the rest is absorbed
  }
  // One named result, returned once, so that it is built in place (no copy of the matrix).
  BxdfSample out = p > 0 ? sample_lobe(k, sf, dir, u1, u2, mode) : BxdfSample{};
  if (p <= 0) out.weight = Mueller::zero();
  // A mixture's lobe weight is its own (share / choice = 1, docs/physics.md, the mixture); a
  // layered material's is share / choice.
  if (adaptive) {
    const double f = share[k] / p;
    out.weight = f * out.weight;
    out.scalar_weight *= f;
  }
  out.valid = out.scalar_weight > 0;
  return out;
}

LobeValue Material::null_transmission(const SurfaceFrame& sf, const Vec3& d) const {
  LobeValue sum;
  for (int k = 0; k < count; ++k) {
    if (share[k] <= 0 || !(lobe_flags(k) & kNull)) continue;
    const LobeValue v = std::visit(
        [&](const auto& l) { return l.delta_value(sf, d, TransportMode::flux); }, lobes[k]);
    sum.m = sum.m + share[k] * v.m;
    sum.scalar += share[k] * v.scalar;
  }
  return sum;
}

LobeValue Material::delta_reflection(const SurfaceFrame& sf, const Vec3& d_in) const {
  LobeValue sum;
  for (int k = 0; k < count; ++k) {
    const unsigned f = lobe_flags(k);
    if (share[k] <= 0 || !(f & kDelta) || !(f & kReflection)) continue;
    const LobeValue v = std::visit(
        [&](const auto& l) { return l.delta_value(sf, d_in, TransportMode::flux); }, lobes[k]);
    sum.m = sum.m + share[k] * v.m;
    sum.scalar += share[k] * v.scalar;
  }
  return sum;
}

}  // namespace stokeslux
