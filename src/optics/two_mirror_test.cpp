// docs/physics.md, the worked check: unpolarized light reflected twice at 45 degrees
// by n = 1.5 surfaces, with the planes of incidence crossed or parallel. Built from 3-D
// directions and normals through the interaction step, not by placing matrices by hand.

#include <gtest/gtest.h>

#include "optics/test_support.h"

#include <cmath>

#include "optics/interaction.h"
#include "optics/material.h"

namespace stokeslux {
namespace {

struct TwoBounces {
  double polarized, scalar;
};

TwoBounces reflect_twice(const Vec3& n1, const Vec3& n2) {
  const Material glass = Material::fresnel(1.5);
  const Vec3 d0{0, 0, -1};
  Stokes light = unpolarized(1, make_frame(d0, {1, 0, 0}));
  double scalar = 1;
  for (const Vec3& n : {n1, n2}) {
    const double cos_i = -dot(light.frame.dir, n);
    EXPECT_NEAR(cos_i, std::sqrt(0.5), 1e-15);  // 45 degrees each time
    const Vec3 d_out = reflect(light.frame.dir, n);
    const LobeValue v = testing::first_delta(glass, SurfaceFrame::from_normal(n), light.frame.dir);
    light = interact(light, n, d_out, v.m);
    scalar *= v.scalar;
  }
  return {light.intensity(), scalar};
}

// The first mirror turns the ray from -z to +y in the y-z plane.
const Vec3 kFirst = normalize(Vec3{0, 1, 1});

TEST(TwoMirrors, CrossedPlanesOfIncidenceGiveRsTimesRp) {
  // Second plane of incidence is the x-y plane: perpendicular to the first.
  const TwoBounces r = reflect_twice(kFirst, normalize(Vec3{1, -1, 0}));
  EXPECT_NEAR(r.polarized, 7.790e-4, 1e-6);
  EXPECT_NEAR(r.scalar, 2.524e-3, 1e-6);
}

TEST(TwoMirrors, ParallelPlanesOfIncidenceGiveTheMeanSquare) {
  const TwoBounces r = reflect_twice(kFirst, normalize(Vec3{0, -1, 1}));
  EXPECT_NEAR(r.polarized, 4.269e-3, 1e-6);
  EXPECT_NEAR(r.scalar, 2.524e-3, 1e-6);
}

TEST(TwoMirrors, ExactValuesFromTheReflectances) {
  const FresnelAmplitudes a = fresnel_amplitudes(1.5, std::sqrt(0.5));
  const TwoBounces crossed = reflect_twice(kFirst, normalize(Vec3{1, -1, 0}));
  const TwoBounces parallel = reflect_twice(kFirst, normalize(Vec3{0, -1, 1}));
  EXPECT_NEAR(crossed.polarized, a.Rs() * a.Rp(), 1e-16);
  EXPECT_NEAR(parallel.polarized, 0.5 * (a.Rs() * a.Rs() + a.Rp() * a.Rp()), 1e-16);
  EXPECT_NEAR(crossed.scalar, a.unpolarized() * a.unpolarized(), 1e-16);
}

}  // namespace
}  // namespace stokeslux
