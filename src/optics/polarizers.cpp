#include "optics/polarizers.h"

#include <cmath>

namespace stokeslux {

Mueller linear_polarizer(double theta) {
  Mueller m0;
  m0(0, 0) = m0(0, 1) = m0(1, 0) = m0(1, 1) = 0.5;
  return rotator(-theta) * m0 * rotator(theta);
}

Mueller linear_retarder(double theta, double delta) {
  // Jones diag(1, exp(-i delta)) in the device frame; with c + i s = J_xx conj(J_yy) =
  // exp(i delta) the block has the same form as eq. 7's.
  const double c = std::cos(delta), s = std::sin(delta);
  Mueller m0 = Mueller::diagonal(1, 1, c, c);
  m0(2, 3) = s;
  m0(3, 2) = -s;
  return rotator(-theta) * m0 * rotator(theta);
}

}  // namespace stokeslux
