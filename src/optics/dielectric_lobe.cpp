#include "optics/dielectric_lobe.h"

#include <cmath>

namespace stokeslux {

bool refract(const Vec3& d, const Vec3& n, double eta, Vec3& out) {
  const double c = dot(d, n);
  const Vec3 toward = c < 0 ? n : -n;  // the unit normal on the incident side
  const double ci = std::fabs(c);
  const double sin2_t = (1 - ci * ci) / (eta * eta);
  if (sin2_t >= 1) return false;
  const double cos_t = std::sqrt(1 - sin2_t);
  // Tangential part scaled by 1 / eta (Snell), normal part cos_t away from the incident side.
  out = d / eta + (ci / eta - cos_t) * toward;
  return true;
}

double DielectricLobe::hint(const SurfaceFrame& sf, const Vec3& dir) const {
  const double R =
      fresnel_amplitudes(relative_index(sf, dir), std::fabs(dot(dir, sf.n))).unpolarized();
  return transmission ? std::max(0.0, 1 - R) : R;
}

bool DielectricLobe::delta_direction(const SurfaceFrame& sf, const Vec3& dir, Vec3& next) const {
  if (!transmission) {
    next = reflect(dir, sf.n);
    return true;
  }
  // Refraction is reversible: the tracing direction refracts as the light does.
  return refract(dir, sf.n, relative_index(sf, dir), next);
}

LobeValue DielectricLobe::delta_value(const SurfaceFrame& sf, const Vec3& d_in,
                                      TransportMode mode) const {
  const double eta = relative_index(sf, d_in), ci = std::fabs(dot(d_in, sf.n));
  LobeValue v;
  if (!transmission) {
    const FresnelAmplitudes a = fresnel_amplitudes(eta, ci);
    v.m = fresnel_mueller(a);
  } else {
    v.m = fresnel_transmission_mueller(fresnel_transmission(eta, ci));
    if (mode == TransportMode::radiance) v.m = (eta * eta) * v.m;
  }
  v.scalar = v.m(0, 0);
  return v;
}

}  // namespace stokeslux
