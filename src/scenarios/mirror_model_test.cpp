// The constant-reflectance mirror: as a material, and as the third model riding on the
// Fresnel paths (simulation.compare_mirror).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "optics/fresnel.h"
#include "scenarios/test_scenes.h"
#include "transport/local_estimate.h"

namespace stokeslux {
namespace {

using testing::paper_room;
using testing::run;

// The one-plate scene of specular_paths_test: a disc at z = 0.5 shining up at a plate at
// z = 1, detectors on the floor seeing its mirror image at z = 1.5.
const char* kPlate = R"(
materials: {chrome: {type: mirror, reflectance: 0.35}, glass: {type: fresnel, ior: 1.5}}
surfaces: [{type: rect, center: [0, 0, 1], u: [6, 0, 0], v: [0, 6, 0], material: chrome}]
lights: [{type: disc, center: [0, 0, 0.5], normal: [0, 0, 1], radius: 0.2, flux: 1000}]
detectors:
  - {name: steep, position: [0.6, 0, 0], normal: [0, 0, 1]}
  - {name: oblique, position: [2.5, 0.5, 0], normal: [0, 0, 1]}
  - {name: grazing, position: [5, 0, 0], normal: [0, 0, 1]}
simulation: {seed: 21}
)";

// The mirrored source's direct illuminance at `det`: the disc's image at z = 1.5, facing
// down, all cosines 1.5 / d.
double image_illuminance(const Vec3& det, double L) {
  return testing::integrate_disc({0, 0, 1.5}, {0, 0, -1}, 0.2, [&](const Vec3& image) {
    const double d = length(det - image), c = 1.5 / d;
    return L * c * c / (d * d);
  });
}

TEST(MirrorModel, OneBounceGivesRTimesTheMirroredSourceAtAnyAngle) {
  const SceneFile f = load_scene_text(kPlate, "plate.yaml");
  const double L = f.scene.lights[0].radiance();
  const RunResult c = run(f, EstimatorKind::complete, 400000);
  const RunResult b = run(f, EstimatorKind::backward, 400000);
  for (std::size_t i = 0; i < f.scene.detectors.size(); ++i) {
    const double expected = 0.35 * image_illuminance(f.scene.detectors[i].position, L);
    for (const RunResult* r : {&c, &b}) {
      const DetectorResult& d = r->detectors[i];
      EXPECT_NEAR(d.pol.mean, expected, 4 * d.pol.err) << f.scene.detectors[i].name;
      EXPECT_NEAR(d.pol.mean, expected, 0.1 * expected) << f.scene.detectors[i].name;
      EXPECT_EQ(d.diff.mean, 0);  // polarization-neutral: pol and scalar agree exactly
    }
  }
}

TEST(MirrorModel, RidesOnFresnelPathsWithTheMirrorsAnswer) {
  // A glass plate, compared with a 0.35 mirror on the same paths.
  const SceneFile f =
      load_scene_text(kPlate, "plate.yaml",
                      {{"surfaces.0.material", "glass"}, {"simulation.compare_mirror", "0.35"}});
  const double L = f.scene.lights[0].radiance();
  const RunResult c = run(f, EstimatorKind::complete, 200000);
  for (std::size_t i = 0; i < f.scene.detectors.size(); ++i) {
    const double expected = 0.35 * image_illuminance(f.scene.detectors[i].position, L);
    const DetectorResult& d = c.detectors[i];
    EXPECT_NEAR(d.reweighted.mean, expected, 4 * d.reweighted.err) << f.scene.detectors[i].name;
    // dE_angular is Fresnel's angular dependence against the mirror, paired on the same
    // paths: (R_u(theta) - 0.35) times the image's radiance over the disc, with an error
    // below that of two independent runs (the terms move together).
    const Vec3 det = f.scene.detectors[i].position;
    const double angular =
        testing::integrate_disc({0, 0, 1.5}, {0, 0, -1}, 0.2, [&](const Vec3& image) {
          const double dist = length(det - image), c = 1.5 / dist;
          return (fresnel_amplitudes(1.5, c).unpolarized() - 0.35) * L * c * c / (dist * dist);
        });
    EXPECT_NEAR(d.reweighted_diff.mean, angular, 4 * d.reweighted_diff.err + 1e-6 * expected)
        << f.scene.detectors[i].name;
    EXPECT_LT(d.reweighted_diff.err, std::hypot(d.scalar.err, d.reweighted.err));
  }
  for (const DetectorResult& d : c.detectors)
    EXPECT_LT(d.reweighted_diff.mean, -4 * d.reweighted_diff.err);
}

TEST(MirrorModel, AgreesWithASeparateRunOfTheMirrorMaterial) {
  const SceneFile ride =
      paper_room({{"simulation.compare_mirror", "0.5"}, {"simulation.seed", "3"}});
  const SceneFile alone = paper_room(
      {{"materials.wall",
        "{type: mix, specular: mirror, specular_fraction: 0.6, specular_reflectance: 0.5, "
        "diffuse_reflectance: 0.5}"},
       {"simulation.seed", "4"}});
  // The mirror material's specular part is its strong one: the balance gives it several
  // passes per history (specular_split), so fewer histories reach the same errors.
  const RunResult a = run(ride, EstimatorKind::complete, 30000);
  const RunResult b = run(alone, EstimatorKind::complete, 30000);
  for (std::size_t i = 0; i < a.detectors.size(); ++i) {
    const Estimate &x = a.detectors[i].reweighted, &y = b.detectors[i].scalar;
    EXPECT_NEAR(x.mean, y.mean, 4 * std::hypot(x.err, y.err)) << i;
    EXPECT_GT(x.mean, 1.2 * a.detectors[i].scalar.mean);  // far brighter than Fresnel glass
  }
}

TEST(MirrorModel, WithoutASpecularPartTheThreeModelsAgreeExactly) {
  const SceneFile f =
      paper_room({{"materials.wall.specular_fraction", "0"}, {"simulation.compare_mirror", "0.5"}});
  for (EstimatorKind k : {EstimatorKind::local, EstimatorKind::complete, EstimatorKind::backward}) {
    const RunResult r = run(f, k, 20000);
    for (const DetectorResult& d : r.detectors) {
      EXPECT_EQ(d.pol.mean, d.scalar.mean) << estimator_name(k);
      EXPECT_EQ(d.reweighted.mean, d.scalar.mean) << estimator_name(k);
      EXPECT_EQ(d.reweighted_diff.mean, 0) << estimator_name(k);
    }
  }
}

}  // namespace
}  // namespace stokeslux
