#include "optics/sheet_lobe.h"

#include <cmath>

#include "optics/polarizers.h"

namespace stokeslux {

LobeValue SheetLobe::delta_value(const SurfaceFrame& sf, const Vec3& d, TransportMode) const {
  // The axis in the sheet's plane, then seen from the ray (Korger et al. 2013).
  const Vec3 on_sheet = axis - dot(axis, sf.n) * sf.n;
  const Vec3 effective = perpendicular_to(d, on_sheet);
  const Vec3 s = sf.axis(d);
  const double theta = std::atan2(dot(effective, cross(d, s)), dot(effective, s));
  if (kind == Kind::retarder) return {linear_retarder(theta, retardance), 1.0};
  return {linear_diattenuator(theta, transmittance, extinction),
          0.5 * (transmittance + extinction)};
}

}  // namespace stokeslux
