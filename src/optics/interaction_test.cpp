#include "optics/interaction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "optics/fresnel.h"
#include "optics/material.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

TEST(Interaction, OutgoingFrameIsPerpendicularToThePlaneOfReflection) {
  const Vec3 n{0, 0, 1};
  const Vec3 d_in = normalize(Vec3{1, 0.5, -1});
  const Vec3 d_out = reflect(d_in, n);
  const Stokes in = unpolarized(1, make_frame(d_in, {0, 0, 1}));
  const Stokes out = interact(in, n, d_out, fresnel_mueller(1.5, -dot(d_in, n)));
  EXPECT_NEAR(dot(out.frame.ref, d_out), 0, 1e-15);
  EXPECT_NEAR(dot(out.frame.ref, n), 0, 1e-15);
  EXPECT_NEAR(length(out.frame.ref), 1, 1e-15);
  EXPECT_EQ(out.frame.dir.z, d_out.z);
  // Unpolarized light reflects s-polarized: L1 > 0 along the perpendicular axis.
  EXPECT_GT(out.L[1], 0);
}

TEST(Interaction, ResultDoesNotDependOnTheIncomingReferenceAxis) {
  Rng rng(5, 0);
  const Vec3 n = normalize(Vec3{0.2, -0.1, 1});
  const Vec3 d_in = normalize(Vec3{0.7, 0.2, -0.6});
  const Vec3 d_out = reflect(d_in, n);
  const Mueller m = fresnel_mueller(Complex(0.96, 6.69), -dot(d_in, n));
  const Stokes in{testing::random_stokes(rng, 1, 0.8), make_frame(d_in, {1, 0, 0})};
  const Stokes ref_out = interact(in, n, d_out, m);
  for (int trial = 0; trial < 50; ++trial) {
    const Stokes other = in.in_frame(perpendicular_to(d_in, testing::random_unit(rng)));
    const Stokes out = interact(other, n, d_out, m).in_frame(ref_out.frame.ref);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(out.L[i], ref_out.L[i], 1e-13);
  }
}

TEST(Interaction, NormalMayFaceEitherSide) {
  Rng rng(6, 0);
  const Vec3 n{0, 0, 1};
  const Vec3 d_in = normalize(Vec3{-0.3, 0.4, -1});
  const Vec3 d_out = reflect(d_in, n);
  const Mueller m = fresnel_mueller(1.5, -dot(d_in, n));
  const Stokes in{testing::random_stokes(rng, 2, 1), make_frame(d_in, {0, 1, 0})};
  const Stokes a = interact(in, n, d_out, m);
  const Stokes b = interact(in, -n, d_out, m).in_frame(a.frame.ref);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(a.L[i], b.L[i], 1e-14);
}

TEST(Interaction, NormalIncidenceNeedsNoPlaneOfIncidence) {
  const Vec3 n{0, 0, 1};
  const Stokes in{{1, 0.6, 0.8, 0}, {{0, 0, -1}, {1, 0, 0}}};
  const Stokes out = interact(in, n, {0, 0, 1}, fresnel_mueller(1.5, 1));
  // eq. 8: 0.04 diag(1, 1, -1, -1) in the frame (x, d_out x x, d_out).
  EXPECT_NEAR(out.L[0], 0.04, 1e-15);
  EXPECT_NEAR(out.L[1], 0.04 * 0.6, 1e-15);
  EXPECT_NEAR(out.L[2], -0.04 * 0.8, 1e-15);
  EXPECT_EQ(out.frame.ref.x, 1);
}

TEST(Interaction, ScalarTwinIsTheUnpolarizedReflectance) {
  // A lobe's scalar twin: for Fresnel reflection the unpolarized reflectance.
  const SurfaceFrame sf = SurfaceFrame::from_normal({0, 0, 1});
  const Vec3 d_in{std::sin(1.0), 0, -std::cos(1.0)};
  EXPECT_DOUBLE_EQ(Material::fresnel(1.5).delta_reflection(sf, d_in).scalar,
                   fresnel_amplitudes(1.5, std::cos(1.0)).unpolarized());
}

}  // namespace
}  // namespace stokeslux
