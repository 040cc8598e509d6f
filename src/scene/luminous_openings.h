#pragma once
// The luminous openings of point-like lights (Light::opening) as what a camera sees: a
// point has no area, so a pinhole's ray never hits one; its opening glows with the
// luminance its intensity implies, L = I(w) / A_proj(w) (the glare rating's, scene/glare.h),
// seen from below (its bottom, facing the luminaire's nadir) and from the sides (its
// luminous height). Only the walks that start at a camera and have met only delta lobes
// (mirrors, glass) look for them: for every other path a point-like light's light is
// next-event estimation's, and seeing its opening too would count it twice.

#include "core/vec3.h"

namespace stokeslux {

struct Light;
struct Scene;

struct OpeningHit {
  int light = -1;  // -1: none
  double t = 0;    // the distance along the ray
};

// The nearest luminous face of an opening the ray (origin, unit dir) enters before t_max:
// the bottom from below, the sides from outside (the top is not luminous and not seen).
OpeningHit hit_opening(const Scene& scene, const Vec3& origin, const Vec3& dir, double t_max);

// The luminance (cd/m^2) of light `light`'s opening seen along unit w, leaving the light:
// its intensity towards w over the opening's area projected on w (0 where it has none).
double opening_luminance(const Light& light, const Vec3& w);

}  // namespace stokeslux
