#pragma once
// The mixture of eq. 21 for Mueller matrices: rho = a rho_F + (1 - a) rho_D. As a single
// matrix this is only meaningful where both lobes act on the same pair of directions; the
// materials of optics/material.h keep the lobes apart because one of them is a delta.

#include "core/mueller.h"

namespace stokeslux {

constexpr Mueller mixture(double a, const Mueller& specular, const Mueller& diffuse) {
  return a * specular + (1 - a) * diffuse;
}

}  // namespace stokeslux
