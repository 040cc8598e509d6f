// The frame-free oracle of docs/physics.md: carry the 3x3 coherency matrix
// G = <E E^H> in world coordinates through chains of specular reflections with the
// world-space Jones matrix J = r_s s s^T + r_p p_out p_in^T, and compare with the
// Stokes/Mueller path through the interaction step, for any number of bounces, any
// source polarization, dielectrics, metals and mirrors. Frame sign or handedness errors
// cannot hide from this.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "optics/coherency_oracle.h"
#include "optics/interaction.h"
#include "optics/material.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

using namespace testing;

// World-space Jones matrix of one reflection (docs/physics.md).
Mat3 jones(const Vec3& d_in, const Vec3& n, const Vec3& d_out, Complex rs, Complex rp,
           const Vec3& fallback) {
  const Vec3 s = plane_of_incidence_axis(d_in, n, fallback);
  return add(outer(s, s, rs), outer(cross(d_out, s), cross(d_in, s), rp));
}

void run_chains(int bounces, int chains, std::uint64_t seed) {
  const Material kinds[] = {Material::fresnel(1.5), Material::fresnel(Complex(0.96, 6.69)),
                            Material::fresnel(Complex(1.2, 2.1)), Material::mirror(0.64)};
  Rng rng(seed, bounces);
  for (int chain = 0; chain < chains; ++chain) {
    const Vec3 d0 = testing::random_unit(rng);
    Stokes light{testing::random_stokes(rng, 1, chain % 3 == 0 ? 1.0 : rng.uniform()),
                 make_frame(d0, testing::random_unit(rng))};
    Mat3 g = coherency(light);
    for (int b = 0; b < bounces; ++b) {
      const Material& m = kinds[static_cast<int>(rng.uniform() * 4)];
      Vec3 n = testing::random_unit(rng);
      if (dot(n, light.frame.dir) > 0) n = -n;
      const double cos_i = -dot(light.frame.dir, n);
      const Vec3 d_out = reflect(light.frame.dir, n);
      Complex rs, rp;
      const auto& lobe = std::get<SpecularLobe>(m.lobes[0]);
      if (lobe.model == SpecularLobe::Model::mirror) {
        rs = -std::sqrt(lobe.reflectance);
        rp = std::sqrt(lobe.reflectance);
      } else {
        const FresnelAmplitudes a = fresnel_amplitudes(lobe.ior, cos_i);
        rs = a.rs;
        rp = a.rp;
      }
      const Mat3 j = jones(light.frame.dir, n, d_out, rs, rp, light.frame.ref);
      g = mul(mul(j, g), adjoint(j));
      light = interact(light, n, d_out,
                       testing::first_delta(m, SurfaceFrame::from_normal(n), light.frame.dir).m);
    }
    const StokesVector oracle = stokes_of(g, light.frame);
    const double trace = (g[0][0] + g[1][1] + g[2][2]).real();
    EXPECT_NEAR(light.L[0], trace, 1e-12 + 1e-10 * trace);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(light.L[i], oracle[i], 1e-12 + 1e-10 * trace)
          << bounces << " bounces, component " << i;
  }
}

TEST(JonesOracle, CoherencyRoundTripsStokes) {
  Rng rng(30, 0);
  for (int i = 0; i < 100; ++i) {
    const Stokes s{testing::random_stokes(rng, 1, rng.uniform()),
                   make_frame(testing::random_unit(rng), testing::random_unit(rng))};
    const StokesVector back = stokes_of(coherency(s), s.frame);
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(back[k], s.L[k], 1e-14);
  }
}

TEST(JonesOracle, OneBounce) {
  run_chains(1, 2000, 31);
}
TEST(JonesOracle, TwoBounces) {
  run_chains(2, 2000, 32);
}
TEST(JonesOracle, ThreeBounces) {
  run_chains(3, 2000, 33);
}
TEST(JonesOracle, SixBounces) {
  run_chains(6, 2000, 34);
}

TEST(JonesOracle, NormalIncidenceReflectsTheWorldFieldByTheAmplitude) {
  // (1 - n)/(1 + n) times the incident field, in world coordinates.
  const Vec3 d{0, 0, -1}, n{0, 0, 1};
  const Stokes in{{1, 1, 0, 0}, {d, {1, 0, 0}}};  // polarized along world x
  const Stokes out = interact(in, n, -d, fresnel_mueller(1.5, 1));
  EXPECT_NEAR(out.frame.ref.x * out.frame.ref.x, 1, 1e-15);
  EXPECT_NEAR(out.L[1], 0.04, 1e-15);  // still along world x
}

}  // namespace
}  // namespace stokeslux
