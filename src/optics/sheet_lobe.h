#pragma once
// Thin, two-sided, direction-preserving sheets: a linear polarizer (diattenuator) or a
// linear retarder, with its axis a world direction projected onto the sheet. For an
// oblique ray the effective axis is the sheet's axis projected onto the plane
// perpendicular to the ray (the tilted-polarizer model of Korger et al. 2013); the
// Mueller matrix of optics/polarizers.h is then built at that axis's angle in the frame
// SurfaceFrame::axis(d) names. Light that a polarizer blocks is absorbed. A null lobe:
// shadow rays pass the sheet with its matrix.
// Scalar twin: a polarizer is a neutral filter of (transmittance + extinction) / 2, a
// retarder passes everything.

#include "optics/lobe.h"

namespace stokeslux {

struct SheetLobe : LobeDefaults {
  enum class Kind { polarizer, retarder };
  Kind kind = Kind::polarizer;
  Vec3 axis{1, 0, 0};        // world direction (the transmission or the fast axis)
  double transmittance = 1;  // polarizer: along the axis
  double extinction = 0;     // polarizer: across the axis
  double retardance = 0;     // retarder, radians

  unsigned flags() const { return kTransmission | kDelta | kNull; }
  double hint(const SurfaceFrame& sf, const Vec3& dir) const {
    return delta_value(sf, dir, TransportMode::flux).scalar;
  }
  bool delta_direction(const SurfaceFrame&, const Vec3& dir, Vec3& next) const {
    next = dir;
    return true;
  }
  LobeValue delta_value(const SurfaceFrame& sf, const Vec3& d, TransportMode) const;
};

}  // namespace stokeslux
