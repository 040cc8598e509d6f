#pragma once
// The one interaction step every estimator uses (docs/physics.md, eq. 4-5):
//   L_out = R_out * M(theta) * R_in * L_in
// rotate the incoming Stokes vector into the plane-of-incidence frame, apply the surface's
// Mueller matrix, and express the result in the outgoing frame.
//
// Frames: s = normalize(d_in x N) is perpendicular to the plane of incidence; the
// incoming frame is (s, d_in x s, d_in). The outgoing reference axis is
// normalize(d_out x N), perpendicular to the plane of (N, d_out); for the mirror direction
// of eq. 6 and for the refracted one that is s itself, so specular Mueller matrices
// (optics/fresnel.h) apply as they are. When d_in or d_out is along N the plane is
// undefined and the surface's tangent serves (optics/surface_frame.h), the same axis the
// lobes build their matrices in.
//
// This is the one place where Stokes vectors and importance rows change frames; lobes
// only build matrices in the frames SurfaceFrame::axis() names.

#include <array>

#include "core/stokes.h"
#include "optics/surface_frame.h"

namespace stokeslux {

// m is the material's Mueller matrix in the plane-of-incidence frames (per unit incoming
// flux for a delta lobe, per steradian for a BRDF). The normal may face either side.
Stokes interact(const Stokes& in, const SurfaceFrame& sf, const Vec3& d_out, const Mueller& m);
inline Stokes interact(const Stokes& in, const Vec3& normal, const Vec3& d_out, const Mueller& m) {
  return interact(in, SurfaceFrame::from_normal(normal), d_out, m);
}

// Importance: the adjoint of a Stokes vector, for paths traced from the detector back
// towards the lights (docs/physics.md, eq. 5 read right to left). `row` is the first row of the
// path's transfer matrix: the detector's reading is row . L for light of Stokes vector L
// travelling along frame.dir in `frame`. A detector reads intensity, so a fresh path has
// row = (W, 0, 0, 0), and only this row of the 4x4 product ever matters.
struct Importance {
  StokesVector row{};
  Frame frame;  // frame.dir: the direction the light travels, towards the detector

  double first() const { return row[0]; }  // the row's intensity entry
  void scale(double f) {
    for (double& x : row)
      x *= f;
  }
};

// A camera pixel's importance: all four rows of the path's transfer matrix, so the pixel
// reads the whole Stokes vector (S0..S3 in frame.ref's frame). A fresh one is the identity.
struct FullImportance {
  std::array<StokesVector, 4> rows{};
  Frame frame;

  double first() const { return rows[0][0]; }
  void scale(double f) {
    for (StokesVector& r : rows)
      for (double& x : r)
        x *= f;
  }
};

// One interaction step backwards: `out` is the importance of light leaving the surface
// along out.frame.dir; the result is the importance of light arriving along d_in, in the
// plane-of-incidence frame of d_in. row_new = row . R(out axis -> out.frame) . m, with the
// same frames as interact(), so that (interact_adjoint(w, ...).row . L) equals
// (w.row . interact(L, ...).L) for every L.
Importance interact_adjoint(const Importance& out, const SurfaceFrame& sf, const Vec3& d_in,
                            const Mueller& m);
// The same step for each of the four rows.
FullImportance interact_adjoint(const FullImportance& out, const SurfaceFrame& sf, const Vec3& d_in,
                                const Mueller& m);
inline Importance interact_adjoint(const Importance& out, const Vec3& normal, const Vec3& d_in,
                                   const Mueller& m) {
  return interact_adjoint(out, SurfaceFrame::from_normal(normal), d_in, m);
}
inline FullImportance interact_adjoint(const FullImportance& out, const Vec3& normal,
                                       const Vec3& d_in, const Mueller& m) {
  return interact_adjoint(out, SurfaceFrame::from_normal(normal), d_in, m);
}

// The reading row . L with the light's Stokes vector rotated into the importance's frame
// (same direction).
double measure(const Importance& w, const Stokes& light);
// All four readings of a full importance (S0..S3 at the pixel).
std::array<double, 4> measure_all(const FullImportance& w, const Stokes& light);

// A matrix m that maps components in frame (d_in, a_in) to (d_out, a_out), re-expressed
// in the frames (d_in, b_in) and (d_out, b_out) (all axes perpendicular to their
// directions): R(a_out -> b_out) m R(b_in -> a_in). Lobes whose physics lives in frames of
// their own (a microfacet's plane of incidence) and composed sheets use it.
Mueller reframe(const Mueller& m, const Vec3& d_in, const Vec3& a_in, const Vec3& b_in,
                const Vec3& d_out, const Vec3& a_out, const Vec3& b_out);

// Light travelling along frame.dir after an element that preserves its direction and acts
// by m in `frame` (a shadow ray's sheets): the Stokes vector turned into that frame, then m.
Stokes pass_through(const Stokes& light, const Frame& frame, const Mueller& m);

}  // namespace stokeslux
