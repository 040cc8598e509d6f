// Physical realizability of every material (docs/physics.md): for random incidence
// angles and random fully or partially polarized inputs, the reflected light satisfies
// L0 >= |(L1, L2, L3)| and carries no more intensity than came in.

#include <gtest/gtest.h>

#include <cmath>

#include "optics/interaction.h"
#include "optics/material.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

TEST(Realizability, EveryMaterialMapsPhysicalLightToPhysicalLight) {
  const Material materials[] = {
      Material::lambert(0.5),
      Material::lambert(1.0),
      Material::fresnel(1.5),
      Material::fresnel(Complex(0.96, 6.69)),
      Material::fresnel(Complex(0.2, 3.0)),
      Material::mix(0.6, 1.5, 0.5),
      Material::mirror(0.9),
      Material::mix_mirror(0.4, 1.0, 0.8),
  };
  Rng rng(21, 0);
  int checked = 0;
  for (const Material& material : materials) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Vec3 n = testing::random_unit(rng);
      Vec3 d_in = testing::random_unit(rng);
      if (dot(d_in, n) == 0) continue;
      const double dop = trial % 2 ? 1.0 : rng.uniform();
      const Stokes in{testing::random_stokes(rng, 1 + rng.uniform(), dop),
                      make_frame(d_in, testing::random_unit(rng))};
      const SurfaceFrame sf = SurfaceFrame::from_normal(n);
      const BxdfSample s = material.sample(sf, d_in, rng.uniform(), rng.uniform(), rng.uniform(),
                                           TransportMode::flux);
      if (!s.valid) continue;
      const Stokes out = interact(in, sf, s.direction, s.weight);
      const double pol = std::sqrt(out.L[1] * out.L[1] + out.L[2] * out.L[2] + out.L[3] * out.L[3]);
      EXPECT_GE(out.L[0] + 1e-12, pol);
      EXPECT_LE(out.L[0], in.L[0] + 1e-12);
      EXPECT_GE(out.L[0], -1e-15);
      EXPECT_LE(s.scalar_weight * in.L[0], in.L[0] + 1e-12);
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
}

TEST(Realizability, SpecularMatricesAtEveryAngle) {
  const Complex indices[] = {1.5, 1.33, 2.4, Complex(0.96, 6.69), Complex(2.9, 3.0), 0.7};
  Rng rng(22, 0);
  for (Complex n : indices)
    for (int i = 0; i <= 900; ++i) {
      const Mueller m = fresnel_mueller(n, std::cos(i * 0.1 * std::numbers::pi / 180));
      const StokesVector out = m * testing::random_stokes(rng, 1, rng.uniform());
      EXPECT_GE(out[0] + 1e-12, std::sqrt(out[1] * out[1] + out[2] * out[2] + out[3] * out[3]));
      EXPECT_LE(out[0], 1 + 1e-12);
    }
}

}  // namespace
}  // namespace stokeslux
