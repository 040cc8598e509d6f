#include "optics/interaction.h"

namespace stokeslux {

Stokes interact(const Stokes& in, const SurfaceFrame& sf, const Vec3& d_out, const Mueller& m) {
  const Stokes local = in.in_frame(sf.axis(in.frame.dir));
  Stokes out;
  out.L = m * local.L;
  out.frame = {d_out, sf.axis(d_out)};
  return out;
}

namespace {

// row . R . m.
StokesVector row_times(const StokesVector& row, const Mueller& r, const Mueller& m) {
  StokesVector rotated;
  for (int j = 0; j < 4; ++j)
    rotated[j] = row[0] * r(0, j) + row[1] * r(1, j) + row[2] * r(2, j) + row[3] * r(3, j);
  StokesVector out;
  for (int j = 0; j < 4; ++j)
    out[j] =
        rotated[0] * m(0, j) + rotated[1] * m(1, j) + rotated[2] * m(2, j) + rotated[3] * m(3, j);
  return out;
}

bool depolarizing(const Mueller& m) {
  return m(0, 1) == 0 && m(0, 2) == 0 && m(0, 3) == 0 && m(1, 0) == 0 && m(2, 0) == 0 &&
         m(3, 0) == 0 && m(1, 1) == 0 && m(2, 2) == 0 && m(3, 3) == 0;
}

}  // namespace

Importance interact_adjoint(const Importance& out, const SurfaceFrame& sf, const Vec3& d_in,
                            const Mueller& m) {
  Importance in;
  if (depolarizing(m)) {
    // A depolarizing lobe reads only intensity, whatever the frames: row . R . m has the
    // single entry row_0 m_00 (R leaves L0 alone). Any axis perpendicular to d_in serves.
    in.row = {out.row[0] * m(0, 0), 0, 0, 0};
    in.frame = {d_in, sf.axis(d_in)};
    return in;
  }
  // The forward step's frames: s from d_in, and the outgoing axis from d_out =
  // out.frame.dir.
  const Vec3 out_axis = sf.axis(out.frame.dir);
  const Vec3 s = sf.axis(d_in);
  // Light leaving in the frame (out_axis) reaches the importance's frame by R(phi); the
  // row vector picks up R(phi) then m on its right.
  const Mueller r = frame_rotation({out.frame.dir, out_axis}, out.frame.ref);
  in.row = row_times(out.row, r, m);
  in.frame = {d_in, s};
  return in;
}

FullImportance interact_adjoint(const FullImportance& out, const SurfaceFrame& sf, const Vec3& d_in,
                                const Mueller& m) {
  FullImportance in;
  in.frame = {d_in, sf.axis(d_in)};
  if (depolarizing(m)) {
    for (int i = 0; i < 4; ++i)
      in.rows[i] = {out.rows[i][0] * m(0, 0), 0, 0, 0};
    return in;
  }
  const Mueller r = frame_rotation({out.frame.dir, sf.axis(out.frame.dir)}, out.frame.ref);
  for (int i = 0; i < 4; ++i)
    in.rows[i] = row_times(out.rows[i], r, m);
  return in;
}

Mueller reframe(const Mueller& m, const Vec3& d_in, const Vec3& a_in, const Vec3& b_in,
                const Vec3& d_out, const Vec3& a_out, const Vec3& b_out) {
  return frame_rotation({d_out, a_out}, b_out) * m * frame_rotation({d_in, b_in}, a_in);
}

Stokes pass_through(const Stokes& light, const Frame& frame, const Mueller& m) {
  Stokes out = light.in_frame(frame.ref);
  out.L = m * out.L;
  return out;
}

std::array<double, 4> measure_all(const FullImportance& w, const Stokes& light) {
  const Stokes l = light.in_frame(w.frame.ref);
  std::array<double, 4> out;
  for (int i = 0; i < 4; ++i)
    out[i] = w.rows[i][0] * l.L[0] + w.rows[i][1] * l.L[1] + w.rows[i][2] * l.L[2] +
             w.rows[i][3] * l.L[3];
  return out;
}

double measure(const Importance& w, const Stokes& light) {
  if (w.row[1] == 0 && w.row[2] == 0 && w.row[3] == 0) return w.row[0] * light.L[0];
  const Stokes l = light.in_frame(w.frame.ref);
  return w.row[0] * l.L[0] + w.row[1] * l.L[1] + w.row[2] * l.L[2] + w.row[3] * l.L[3];
}

}  // namespace stokeslux
