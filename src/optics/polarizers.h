#pragma once
// Polarizing elements as Mueller matrices in a given frame: linear polarizers
// (diattenuators) and linear retarders with their axis at angle theta from the frame's
// reference axis x, measured towards y (the sense of R(phi), eq. 2-3). A device rotated by
// theta acts as R(-theta) M_0 R(theta): rotate into the device's own frame, act, rotate
// back.

#include "core/mueller.h"

namespace stokeslux {

// Ideal linear polarizer with transmission axis at angle theta (radians).
Mueller linear_polarizer(double theta);

// Linear diattenuator (a real sheet polarizer): intensity transmittance t_axis for light
// polarized along the axis at theta, t_cross for light polarized across it. Unpolarized
// light keeps (t_axis + t_cross) / 2. t_axis = 1, t_cross = 0 is linear_polarizer(theta).
Mueller linear_diattenuator(double theta, double t_axis, double t_cross);

// Linear retarder with fast axis at angle theta and retardance delta (radians): the
// component along the slow axis lags by delta. With fields varying as exp(-i omega t) its
// Jones matrix in the device frame is diag(1, exp(i delta)), so c + i s = exp(-i delta) in
// eq. 7's block: [[cos d, -sin d], [sin d, cos d]] on (L2, L3). A quarter-wave plate
// (delta = pi/2) with its fast axis at +45 degrees turns x-polarized light into L3 = -L0
// (the field turns clockwise for an observer facing the oncoming light: right-circular in
// the naming of Born and Wolf and Hecht), y-polarized light into L3 = +L0.
Mueller linear_retarder(double theta, double delta);

}  // namespace stokeslux
