#include "optics/polarizers.h"

#include <cmath>

namespace stokeslux {

Mueller linear_polarizer(double theta) {
  Mueller m0;
  m0(0, 0) = m0(0, 1) = m0(1, 0) = m0(1, 1) = 0.5;
  return rotator(-theta) * m0 * rotator(theta);
}

Mueller linear_diattenuator(double theta, double t_axis, double t_cross) {
  // Jones diag(sqrt(t_axis), sqrt(t_cross)) in the device frame: eq. 7's structure.
  Mueller m0;
  m0(0, 0) = m0(1, 1) = 0.5 * (t_axis + t_cross);
  m0(0, 1) = m0(1, 0) = 0.5 * (t_axis - t_cross);
  m0(2, 2) = m0(3, 3) = std::sqrt(t_axis * t_cross);
  return rotator(-theta) * m0 * rotator(theta);
}

Mueller linear_retarder(double theta, double delta) {
  const double c = std::cos(delta), s = std::sin(delta);
  Mueller m0 = Mueller::diagonal(1, 1, c, c);
  m0(2, 3) = -s;
  m0(3, 2) = s;
  return rotator(-theta) * m0 * rotator(theta);
}

}  // namespace stokeslux
