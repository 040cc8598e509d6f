// The backward (adjoint) interaction step against the forward one: for any chain of
// reflections and any source polarization, the detector reading computed by carrying the
// importance row from the detector back to the source equals the intensity of the
// forward Stokes vector at the detector, and a full importance (a camera's four rows)
// reads all four components of it.

#include <gtest/gtest.h>

#include <vector>

#include "optics/interaction.h"
#include "optics/material.h"
#include "optics/test_support.h"

namespace stokeslux {
namespace {

struct Vertex {
  Vec3 normal;
  Vec3 d_out;
  Mueller m;
};

TEST(Adjoint, ImportanceChainsReadWhatForwardChainsDeliver) {
  const Material kinds[] = {Material::fresnel(1.5), Material::fresnel(Complex(0.96, 6.69)),
                            Material::mirror(0.8), Material::lambert(0.6)};
  Rng rng(40, 0);
  for (int chain = 0; chain < 3000; ++chain) {
    const int bounces = 1 + chain % 6;
    const Vec3 d0 = testing::random_unit(rng);
    const Stokes source{testing::random_stokes(rng, 1, rng.uniform()),
                        make_frame(d0, testing::random_unit(rng))};
    Stokes light = source;
    std::vector<Vertex> path;
    for (int b = 0; b < bounces; ++b) {
      const Material& mat = kinds[static_cast<int>(rng.uniform() * 4)];
      Vec3 n = testing::random_unit(rng);
      if (dot(n, light.frame.dir) > 0) n = -n;
      const SurfaceFrame sf = SurfaceFrame::from_normal(n);
      const BxdfSample s = mat.sample(sf, light.frame.dir, rng.uniform(), rng.uniform(),
                                      rng.uniform(), TransportMode::flux);
      const Mueller m = s.delta() ? s.weight : mat.eval(sf, light.frame.dir, s.direction).m;
      path.push_back({n, s.direction, m});
      light = interact(light, n, s.direction, m);
    }
    // From the detector back: reading (1, 0, 0, 0) in an arbitrary frame; a camera's full
    // importance carries the identity's four rows and reads the whole Stokes vector.
    const Frame at_detector = make_frame(light.frame.dir, testing::random_unit(rng));
    Importance w{{1, 0, 0, 0}, at_detector};
    FullImportance full{{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}, at_detector};
    for (int b = bounces - 1; b >= 0; --b) {
      const Vec3 d_in = b == 0 ? d0 : path[b - 1].d_out;
      w = interact_adjoint(w, path[b].normal, d_in, path[b].m);
      full = interact_adjoint(full, path[b].normal, d_in, path[b].m);
    }
    EXPECT_NEAR(measure(w, source), light.L[0], 1e-12 * (1 + source.L[0])) << bounces;
    const Stokes seen = light.in_frame(at_detector.ref);
    const std::array<double, 4> all = measure_all(full, source);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(all[i], seen.L[i], 1e-12 * (1 + source.L[0])) << bounces << " S" << i;
  }
}

TEST(Adjoint, NormalIncidenceAndUnpolarizedShortcut) {
  const Vec3 n{0, 0, 1};
  const Stokes source{{1, 0.3, -0.4, 0.5}, {{0, 0, -1}, {1, 0, 0}}};
  const Mueller m = fresnel_mueller(Complex(0.96, 6.69), 1);
  const Stokes out = interact(source, n, {0, 0, 1}, m);
  const Importance w =
      interact_adjoint(Importance{{1, 0, 0, 0}, {{0, 0, 1}, {0, 1, 0}}}, n, {0, 0, -1}, m);
  EXPECT_NEAR(measure(w, source), out.L[0], 1e-15);
  EXPECT_EQ(measure({{2, 0, 0, 0}, source.frame}, source), 2);
}

}  // namespace
}  // namespace stokeslux
