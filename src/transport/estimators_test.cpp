// The estimators on scenes built in code, traced here without the runner (test_support.h):
// the local estimate against the disc formula, and the reweighted scalar model against
// the scalar transport of the model's own scene. Whole scenes from scene files, through
// the runner, are in src/scenarios.

#include <gtest/gtest.h>

#include <vector>

#include "scene/mirror_model.h"
#include "transport/complete.h"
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

namespace stokeslux {
namespace {

// A 10 m x 10 m x 3 m room lit by 100 discs under its ceiling (a 10 x 10 grid, fluxes from
// 500 to 1,400 lm), five floor points. `backward` chooses a light for next-event estimation
// with the light tree (scene/light_tree.h), the other estimators start at the lights by flux.
Scene hundred_light_room(double reflectance) {
  Scene s;
  s.materials.push_back(Material::lambert(reflectance));
  s.material_names.push_back("wall");
  add_box(s, {0, 0, 0}, {10, 10, 3}, 0, true);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const Vec3 c{i + 0.5, j + 0.5, 2.9}, n{0, 0, -1};
      s.lights.push_back(Light::disc(c, n, 0.1, 500 + 100 * ((i + 3 * j) % 10)));
      Primitive body = make_disc(c, n, 0.1, -1);
      body.light = static_cast<int>(s.lights.size()) - 1;
      s.primitives.push_back(body);
    }
  const Vec3 points[] = {{5, 5, 0}, {0.3, 0.3, 0}, {2.2, 7.9, 0}, {9.5, 4.1, 0}, {6.6, 0.4, 0}};
  for (const Vec3& p : points)
    s.detectors.push_back({fmt::format("x{}y{}", p.x, p.y), p, {0, 0, 1}});
  s.build();
  return s;
}

// The room's direct light at floor point p: the disc formula summed over its lights.
double direct_from_the_discs(const Scene& s, const Vec3& p) {
  double e = 0;
  for (const Light& l : s.lights)
    e += testing::disc_illuminance(l.radiance(), 0.1, 2.9,
                                   std::hypot(p.x - l.center.x, p.y - l.center.y));
  return e;
}

TEST(Estimators, AHundredLightsChosenByTheTreeGiveTheDiscFormulaInABlackRoom) {
  const Scene s = hundred_light_room(0);
  ASSERT_TRUE(s.tree_selects());
  const testing::Traced t = trace(s, EstimatorKind::backward, both_models(), 20000, 11);
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const double expected = direct_from_the_discs(s, s.detectors[k].position);
    const Estimate e = t.at(k, Channel::pol);
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << s.detectors[k].name;
    EXPECT_NEAR(e.mean, expected, 0.01 * expected) << s.detectors[k].name;
  }
}

TEST(Estimators, AHundredLightsChosenByTheTreeAgreeWithTheWalksFromTheLights) {
  const Scene s = hundred_light_room(0.5);
  const testing::Traced back = trace(s, EstimatorKind::backward, both_models(), 6000, 12);
  const testing::Traced local = trace(s, EstimatorKind::local, both_models(), 1000, 13);
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const Estimate a = back.at(k, Channel::pol), b = local.at(k, Channel::pol);
    EXPECT_NEAR(a.mean, b.mean, 4 * std::hypot(a.err, b.err)) << s.detectors[k].name;
    EXPECT_LT(a.err, 0.01 * a.mean) << s.detectors[k].name;
    EXPECT_LT(b.err, 0.02 * b.mean) << s.detectors[k].name;
  }
}

// Randomized quasi-Monte Carlo (core/history_streams.h): the same analytic reference, with
// an error from its randomizations that is honest (the 4-sigma check) and smaller than
// independent histories give at the same count (the direct light's integrand, a light
// chosen and a point on it, is what the scrambled Sobol' points spread evenly: measured,
// 0.06 to 0.19 times the independent histories' error here).
TEST(Estimators, AHundredLightsByRqmcGiveTheDiscFormulaWithSmallerErrors) {
  const Scene s = hundred_light_room(0);
  const testing::Traced q = trace(s, EstimatorKind::backward, both_models(), 16384, 21, 32);
  const testing::Traced plain = trace(s, EstimatorKind::backward, both_models(), 16384, 21);
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const double expected = direct_from_the_discs(s, s.detectors[k].position);
    const Estimate e = q.at(k, Channel::pol), r = plain.at(k, Channel::pol);
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << s.detectors[k].name;
    EXPECT_NEAR(e.mean, expected, 0.01 * expected) << s.detectors[k].name;
    EXPECT_LT(e.err, 0.5 * r.err) << s.detectors[k].name;
    EXPECT_GT(e.err, 0) << s.detectors[k].name;
  }
}

// The randomizations' error against the scatter of 30 runs of other seeds (their mean
// square error over the results' mean square deviation, summed over the five points):
// the scatter's uncertainty is about 26 % of it, so bounds of 0.5 and 2 are far (measured
// 1.27); errors from the per-history variance, as if RQMC's points were independent, give
// 18 here (errors four times too large).
TEST(Estimators, AHundredLightsByRqmcHaveErrorsMatchingTheScatterOfRuns) {
  const Scene s = hundred_light_room(0);
  constexpr int kSeeds = 30;
  const std::size_t n = s.detectors.size();
  std::vector<double> sum(n), sum2(n), told(n);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const testing::Traced t =
        trace(s, EstimatorKind::backward, both_models(), 2048, 300 + seed, 32);
    for (std::size_t k = 0; k < n; ++k) {
      const Estimate e = t.at(k, Channel::pol);
      sum[k] += e.mean;
      sum2[k] += e.mean * e.mean;
      told[k] += e.err * e.err / kSeeds;
    }
  }
  double scatter = 0, reported = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double m = sum[k] / kSeeds;
    scatter += (sum2[k] / kSeeds - m * m) * kSeeds / (kSeeds - 1);
    reported += told[k];
  }
  EXPECT_GT(reported / scatter, 0.5);
  EXPECT_LT(reported / scatter, 2.0);
}

// complete in the same room: its points near the walls have near fields whose vertices
// gather the light of the history's 100 forward paths (shared light paths,
// transport/complete.h), each path with a Sobol' point of its own under rqmc.
TEST(Estimators, AHundredLightsByCompleteWithSharedNearFieldsAgreeWithTheBackwardWalks) {
  const Scene s = hundred_light_room(0.5);
  ASSERT_TRUE(CompleteEstimator(s, both_models()).shares_light_vertices());
  const testing::Traced back = trace(s, EstimatorKind::backward, both_models(), 6000, 12);
  const testing::Traced plain = trace(s, EstimatorKind::complete, both_models(), 1000, 23);
  const testing::Traced q = trace(s, EstimatorKind::complete, both_models(), 1024, 24, 32);
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const Estimate a = back.at(k, Channel::pol);
    for (const Estimate& b : {plain.at(k, Channel::pol), q.at(k, Channel::pol)}) {
      EXPECT_NEAR(a.mean, b.mean, 4 * std::hypot(a.err, b.err)) << s.detectors[k].name;
      EXPECT_LT(b.err, 0.02 * b.mean) << s.detectors[k].name;
      EXPECT_GT(b.err, 0) << s.detectors[k].name;
    }
  }
}

TEST(Estimators, AHundredLightsByRqmcAgreeWithTheWalksFromTheLights) {
  const Scene s = hundred_light_room(0.5);
  const testing::Traced back = trace(s, EstimatorKind::backward, both_models(), 6000, 22, 32);
  const testing::Traced local = trace(s, EstimatorKind::local, both_models(), 1000, 13);
  for (std::size_t k = 0; k < s.detectors.size(); ++k) {
    const Estimate a = back.at(k, Channel::pol), b = local.at(k, Channel::pol);
    EXPECT_NEAR(a.mean, b.mean, 4 * std::hypot(a.err, b.err)) << s.detectors[k].name;
    EXPECT_LT(a.err, 0.01 * a.mean) << s.detectors[k].name;
    EXPECT_GT(a.err, 0) << s.detectors[k].name;
  }
}

}  // namespace
}  // namespace stokeslux
