#include "core/frame.h"

#include <cmath>

namespace stokeslux {

Vec3 perpendicular_to(const Vec3& d, const Vec3& hint) {
  const Vec3 p = hint - dot(hint, d) * d;
  const double len2 = length_squared(p);
  // Below this the projection has lost most of its significant digits.
  if (len2 > 1e-20 * length_squared(hint) && len2 > 0) return p / std::sqrt(len2);
  Vec3 t, b;
  orthonormal_basis(d, t, b);
  return t;
}

double rotation_angle(const Frame& from, const Vec3& to_ref) {
  return std::atan2(dot(to_ref, from.y()), dot(to_ref, from.ref));
}

}  // namespace stokeslux
