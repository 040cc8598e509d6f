#pragma once
// Polarizing elements as Mueller matrices in a given frame: ideal linear polarizer and
// linear retarder with their axis at angle theta from the frame's reference axis x,
// measured towards y (the sense of R(phi), eq. 2-3). A device rotated by theta acts as
// R(-theta) M_0 R(theta): rotate into the device's own frame, act, rotate back.

#include "core/mueller.h"

namespace stokeslux {

// Ideal linear polarizer with transmission axis at angle theta (radians).
Mueller linear_polarizer(double theta);

// Linear retarder with fast axis at angle theta, retardance delta (radians): the y
// component lags the x component by delta in the device frame, so delta = pi/2 turns
// +45 degree linear light into L3 = -L0 under this file's L3 convention (core/stokes.h).
Mueller linear_retarder(double theta, double delta);

}  // namespace stokeslux
