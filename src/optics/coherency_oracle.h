#pragma once
// The frame-free oracle of docs/physics.md, shared by the oracle tests: the 3x3
// coherency matrix G = <E E^H> of light in world coordinates, built from a Stokes vector
// in its frame and read back in any frame. Test support only.

#include <array>
#include <complex>

#include "core/stokes.h"

namespace stokeslux::testing {

using Complex = std::complex<double>;
using Mat3 = std::array<std::array<Complex, 3>, 3>;

inline Mat3 outer(const Vec3& a, const Vec3& b, Complex k) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = k * a[i] * b[j];
  return r;
}
inline Mat3 add(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][j] + b[i][j];
  return r;
}
inline Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        r[i][j] += a[i][k] * b[k][j];
  return r;
}
inline Mat3 adjoint(const Mat3& a) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = std::conj(a[j][i]);
  return r;
}
// u^T G v for real vectors.
inline Complex project(const Mat3& g, const Vec3& u, const Vec3& v) {
  Complex s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      s += u[i] * g[i][j] * v[j];
  return s;
}

// Coherency matrix of a Stokes vector in frame (x, y, d): G_xx = (L0 + L1)/2,
// G_yy = (L0 - L1)/2, G_xy = <E_x conj(E_y)> = (L2 - i L3)/2 with core/stokes.h's L3 sign.
inline Mat3 coherency(const Stokes& s) {
  const Vec3 x = s.frame.ref, y = s.frame.y();
  const Complex gxy(0.5 * s.L[2], -0.5 * s.L[3]);
  Mat3 g = add(outer(x, x, 0.5 * (s.L[0] + s.L[1])), outer(y, y, 0.5 * (s.L[0] - s.L[1])));
  return add(g, add(outer(x, y, gxy), outer(y, x, std::conj(gxy))));
}

inline StokesVector stokes_of(const Mat3& g, const Frame& f) {
  const Vec3 x = f.ref, y = f.y();
  const double gxx = project(g, x, x).real(), gyy = project(g, y, y).real();
  const Complex gxy = project(g, x, y);
  return {gxx + gyy, gxx - gyy, 2 * gxy.real(), -2 * gxy.imag()};
}

inline Mat3 scaled(const Mat3& a, double k) {
  Mat3 r = a;
  for (auto& row : r)
    for (Complex& x : row)
      x *= k;
  return r;
}

}  // namespace stokeslux::testing
