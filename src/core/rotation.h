#pragma once
// Rotations given as the scene format writes them: degrees about x, then y, then z
// (R = Rz Ry Rx), as 3x3 matrices acting on column vectors.

#include <array>
#include <cmath>
#include <numbers>

#include "core/vec3.h"

namespace stokeslux {

struct Rotation {
  std::array<Vec3, 3> rows{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};

  Vec3 operator*(const Vec3& v) const {
    return {dot(rows[0], v), dot(rows[1], v), dot(rows[2], v)};
  }
  Rotation operator*(const Rotation& o) const {
    Rotation r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 3; ++k)
          s += rows[i][k] * o.rows[k][j];
        (j == 0 ? r.rows[i].x : j == 1 ? r.rows[i].y : r.rows[i].z) = s;
      }
    return r;
  }

  static Rotation about_axis(int axis, double degrees) {
    const double a = degrees * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
    Rotation r;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    auto set = [&](int row, int col, double v) {
      Vec3& x = r.rows[row];
      (col == 0 ? x.x : col == 1 ? x.y : x.z) = v;
    };
    set(i, i, c);
    set(i, j, -s);
    set(j, i, s);
    set(j, j, c);
    return r;
  }
  // Degrees about x, then y, then z.
  static Rotation from_degrees(const Vec3& xyz) {
    return about_axis(2, xyz.z) * about_axis(1, xyz.y) * about_axis(0, xyz.x);
  }
};

}  // namespace stokeslux
