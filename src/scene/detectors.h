#pragma once
// Illuminance detectors: a point with the normal of the surface it measures on. Light
// counts from the normal's hemisphere only, weighted by the cosine (illuminance). A
// detector reads intensity, so polarization enters only through the light's history.

#include <string>

#include "core/vec3.h"

namespace stokeslux {

struct PointDetector {
  std::string name;
  Vec3 position;
  Vec3 normal;  // unit
  // The receiving disc of analog simulation (estimator direct): photons crossing it count.
  double radius = 0.02;
};

}  // namespace stokeslux
