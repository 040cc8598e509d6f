#pragma once
// 4x4 Mueller matrices acting on Stokes component vectors (docs/physics.md).
// A Mueller matrix maps components given in an input frame to components in an output
// frame; which frames those are is the caller's contract (see optics/interaction.h).

#include <array>

namespace stokeslux {

using StokesVector = std::array<double, 4>;

struct Mueller {
  std::array<std::array<double, 4>, 4> m;

  constexpr Mueller() : m{} {}
  // Left unwritten, for results that every path assigns before use: zeroing 128 bytes at
  // every collision only to overwrite them is measurable in the history loop.
  struct NoInit {};
  explicit Mueller(NoInit) {}

  static constexpr Mueller zero() { return {}; }
  static constexpr Mueller diagonal(double a, double b, double c, double d) {
    Mueller r;
    r.m[0][0] = a;
    r.m[1][1] = b;
    r.m[2][2] = c;
    r.m[3][3] = d;
    return r;
  }
  static constexpr Mueller identity() { return diagonal(1, 1, 1, 1); }

  constexpr double operator()(int i, int j) const { return m[i][j]; }
  constexpr double& operator()(int i, int j) { return m[i][j]; }
};

constexpr Mueller operator*(const Mueller& a, const Mueller& b) {
  Mueller r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k)
        s += a.m[i][k] * b.m[k][j];
      r.m[i][j] = s;
    }
  return r;
}

constexpr StokesVector operator*(const Mueller& a, const StokesVector& v) {
  StokesVector r{};
  for (int i = 0; i < 4; ++i)
    r[i] = a.m[i][0] * v[0] + a.m[i][1] * v[1] + a.m[i][2] * v[2] + a.m[i][3] * v[3];
  return r;
}

constexpr Mueller operator*(double s, Mueller a) {
  for (auto& row : a.m)
    for (double& x : row)
      x *= s;
  return a;
}

constexpr Mueller operator+(Mueller a, const Mueller& b) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      a.m[i][j] += b.m[i][j];
  return a;
}

// R(phi) of eq. 2-3 given cos 2phi and sin 2phi: the change of reference axis by phi about
// the propagation direction. Taking the double-angle values lets frame changes skip trig.
constexpr Mueller rotator_from_double_angle(double cos2, double sin2) {
  Mueller r = Mueller::identity();
  r.m[1][1] = cos2;
  r.m[1][2] = sin2;
  r.m[2][1] = -sin2;
  r.m[2][2] = cos2;
  return r;
}

// R(phi) of eq. 2-3.
Mueller rotator(double phi);

// An ideal depolarizer of reflectance rho (docs/physics.md, Lambertian reflection):
// only element (0,0) is non-zero.
constexpr Mueller depolarizer(double rho) {
  return Mueller::diagonal(rho, 0, 0, 0);
}

}  // namespace stokeslux
