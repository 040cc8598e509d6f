// The estimators on scenes built in code, traced here without the runner (test_support.h):
// the local estimate against the disc formula, and the reweighted scalar model against
// the scalar transport of the model's own scene. Whole scenes from scene files, through
// the runner, are in src/scenarios.

#include <gtest/gtest.h>

#include "scene/mirror_model.h"
#include "transport/test_support.h"

namespace stokeslux {
namespace {

using testing::paper_room_scene;
using testing::trace;

TransportOptions both_models() {
  TransportOptions o;
  o.specular_split = 1;
  return o;
}

TEST(Estimators, LocalEstimateOfABlackRoomIsTheDiscFormula) {
  const Scene s = paper_room_scene(Material::lambert(0));
  const testing::Traced t = trace(s, EstimatorKind::local, both_models(), 20000, 3);
  const double L = s.lights[0].radiance();
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const Vec3 p = s.detectors[k].position;
    const double expected =
        testing::disc_illuminance(L, 0.05, 0.9999, std::hypot(p.x - 0.5, p.y - 0.5));
    const Estimate e = t.at(k, Channel::pol);
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << s.detectors[k].name;
    EXPECT_NEAR(e.mean, expected, 0.02 * expected) << s.detectors[k].name;
    EXPECT_EQ(t.at(k, Channel::diff).mean, 0);  // unpolarized light, no specular lobe
  }
}

// A model identical to the materials: its weight is the scalar one exactly, history by
// history, in every estimator (the per-lobe factors are 1 exactly).
TEST(Estimators, AReweightedModelEqualToTheMaterialsIsTheScalarTransport) {
  Scene s = paper_room_scene(Material::mix(0.6, {1.5, 0}, 0.5));
  s.reweighted = ReweightedModel(s.materials, s.materials);
  TransportOptions o = both_models();
  o.reweighted = true;
  for (EstimatorKind k : {EstimatorKind::local, EstimatorKind::complete, EstimatorKind::backward,
                          EstimatorKind::direct}) {
    const testing::Traced t = trace(s, k, o, k == EstimatorKind::direct ? 20000 : 2000, 5);
    for (std::size_t d = 0; d < s.detectors.size(); ++d) {
      EXPECT_EQ(t.tallies.sum(d, Channel::reweighted).sum, t.tallies.sum(d, Channel::scalar).sum)
          << estimator_name(k) << " " << d;
      EXPECT_EQ(t.tallies.sum(d, Channel::reweighted_diff).sum2, 0)
          << estimator_name(k) << " " << d;
    }
  }
}

// The constant mirror reweighted on the Fresnel room's scalar paths finds what the scalar
// transport of a room whose walls are that mirror finds (other paths, other seed).
TEST(Estimators, ReweightedMirrorModelMatchesTheMirrorRoomsOwnTransport) {
  Scene fresnel = paper_room_scene(Material::mix(0.6, {1.5, 0}, 0.5));
  fresnel.reweighted =
      ReweightedModel(fresnel.materials, constant_mirror_model(fresnel.materials, 0.5));
  const Scene mirror = paper_room_scene(Material::mix_mirror(0.6, 0.5, 0.5));
  TransportOptions o = both_models();
  o.reweighted = true;
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
    const testing::Traced a = trace(fresnel, k, o, 20000, 11);
    const testing::Traced b = trace(mirror, k, both_models(), 20000, 12);
    for (std::size_t d = 0; d < fresnel.detectors.size(); ++d) {
      const Estimate x = a.at(d, Channel::reweighted), y = b.at(d, Channel::scalar);
      EXPECT_NEAR(x.mean, y.mean, 4 * std::hypot(x.err, y.err)) << estimator_name(k) << " " << d;
      EXPECT_NEAR(x.mean, y.mean, 0.1 * y.mean) << estimator_name(k) << " " << d;
      // The mirror reflects 0.5 at every angle, glass 4 % near the normal: much more light.
      EXPECT_GT(x.mean, 1.2 * a.at(d, Channel::scalar).mean) << estimator_name(k) << " " << d;
    }
  }
}

}  // namespace
}  // namespace stokeslux
