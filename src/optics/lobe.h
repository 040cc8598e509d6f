#pragma once
// The lobe interface, as the defaults every lobe type inherits. A lobe is one way a surface
// scatters light; a material (optics/material.h) is a weighted set of lobes. Lobes are
// plain value types held in a std::variant, so calling one costs no indirect call.
//
// Non-delta lobes (flags without kDelta) implement
//   eval(sf, d_in, d_out)            the Mueller BRDF of light arriving along d_in and
//                                    leaving along d_out (per steradian), with its twin
//   pdf(sf, dir, next)               the solid-angle density with which sample() picks the
//                                    tracing direction `next` after `dir`
//   sample(sf, dir, u1, u2, mode)    a next tracing direction and its weight (eval times
//                                    |cos next| over pdf, the Mueller matrix in light order)
// Delta lobes implement
//   delta_direction(sf, dir, next)   the single next tracing direction (false: none, e.g.
//                                    refraction beyond the critical angle)
//   delta_value(sf, d_in, mode)      the Mueller matrix per unit flux of light arriving
//                                    along d_in and leaving along the delta direction
// and all lobes hint(sf, dir): a non-negative weight for choosing among lobes, roughly
// the lobe's albedo for a path arriving along dir.

#include "optics/bxdf.h"
#include "optics/surface_frame.h"

namespace stokeslux {

// What non-delta sampling returns: the next tracing direction and the lobe's own weight.
struct LobeDraw {
  Vec3 next;
  Mueller weight;
  double scalar = 0;
  bool valid = false;
};

struct LobeDefaults {
  LobeValue eval(const SurfaceFrame&, const Vec3&, const Vec3&) const { return {}; }
  double pdf(const SurfaceFrame&, const Vec3&, const Vec3&) const { return 0; }
  LobeDraw sample(const SurfaceFrame&, const Vec3&, double, double, TransportMode) const {
    return {};
  }
  bool delta_direction(const SurfaceFrame&, const Vec3&, Vec3&) const { return false; }
  LobeValue delta_value(const SurfaceFrame&, const Vec3&, TransportMode) const { return {}; }
};

// Reflection lobes leave on the side the light arrived from.
inline bool same_side(const SurfaceFrame& sf, const Vec3& d_in, const Vec3& d_out) {
  return dot(d_in, sf.n) * dot(d_out, sf.n) < 0;
}

// The light's arrival and departure directions for a sampled pair of tracing directions:
// forward paths trace along the light, backward paths against it.
inline void light_order(const Vec3& dir, const Vec3& next, TransportMode mode, Vec3& d_in,
                        Vec3& d_out) {
  if (mode == TransportMode::flux) {
    d_in = dir;
    d_out = next;
  } else {
    d_in = -next;
    d_out = -dir;
  }
}

}  // namespace stokeslux
