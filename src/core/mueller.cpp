#include "core/mueller.h"

#include <cmath>

namespace stokeslux {

Mueller rotator(double phi) {
  return rotator_from_double_angle(std::cos(2 * phi), std::sin(2 * phi));
}

}  // namespace stokeslux
