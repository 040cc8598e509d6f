// Scenes whose answer needs specular-to-detector paths, with references derived from the
// formulas (docs/physics.md): one Fresnel plate, and two plates at 45 degrees whose
// planes of incidence are crossed or parallel.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "optics/interaction.h"
#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

using testing::run;

using testing::integrate_disc;

void expect_matches(const Estimate& e, double expected, const std::string& what) {
  EXPECT_NEAR(e.mean, expected, 4 * e.err) << what;
  EXPECT_NEAR(e.mean, expected, 0.1 * expected) << what;  // absolute sanity bound
  EXPECT_LT(e.err, 0.05 * expected) << what;
}

TEST(SpecularPaths, OneFresnelPlateSeenFromBelow) {
  // A disc light at z = 0.5 shining up at a glass plate at z = 1; detectors on the floor
  // see only its mirror image, at z = 1.5, through one Fresnel reflection.
  const char* text = R"(
materials: {glass: {type: fresnel, ior: 1.5}}
surfaces: [{type: rect, center: [0, 0, 1], u: [6, 0, 0], v: [0, 6, 0], material: glass}]
lights: [{type: disc, center: [0, 0, 0.5], normal: [0, 0, 1], radius: 0.2, flux: 1000}]
detectors:
  - {name: near, position: [0.5, 0, 0], normal: [0, 0, 1]}
  - {name: mid, position: [1.0, 0.3, 0], normal: [0, 0, 1]}
  - {name: brewster, position: [2.25, 0, 0], normal: [0, 0, 1]}
simulation: {seed: 11}
)";
  const SceneFile f = load_scene_text(text, "plate");
  const double L = f.scene.lights[0].radiance();
  const RunResult complete = run(f, EstimatorKind::complete, 300000);
  const RunResult backward = run(f, EstimatorKind::backward, 300000);
  const RunResult local = run(f, EstimatorKind::local, 100000);
  for (std::size_t i = 0; i < f.scene.detectors.size(); ++i) {
    const Vec3 det = f.scene.detectors[i].position;
    // Unfolded: the source point's image y' = y + (0, 0, 1); all three cosines are 1.5 / D.
    const double expected = integrate_disc({0, 0, 0.5}, {0, 0, 1}, 0.2, [&](const Vec3& y) {
      const Vec3 image = y + Vec3{0, 0, 1};
      const double d = length(det - image), c = 1.5 / d;
      return L * fresnel_amplitudes(1.5, c).unpolarized() * c * c / (d * d);
    });
    const std::string name = f.scene.detectors[i].name;
    expect_matches(complete.detectors[i].pol, expected, name + " complete");
    expect_matches(backward.detectors[i].pol, expected, name + " backward");
    // One reflection of unpolarized light: polarization cannot change the intensity.
    EXPECT_NEAR(complete.detectors[i].diff.mean, 0, 1e-9 * expected) << name;
    EXPECT_EQ(local.detectors[i].pol.mean, 0) << name;  // the paper's method sees nothing
  }
}

// Two 45-degree glass plates: light from a disc at (0, 0, 2) facing down hits plate 1 at
// the origin (normal (0, 1, 1)/sqrt 2), goes along +y to plate 2 at (0, 2, 0) and from
// there to the detector. Plate 2's normal makes the planes of incidence crossed or
// parallel.
struct TwoPlates {
  Vec3 n2, u2, v2, det, det_normal;
};

double two_plate_reference(const TwoPlates& g, bool polarized, double L) {
  const Vec3 c1{0, 0, 0}, n1 = normalize(Vec3{0, 1, 1}), c2{0, 2, 0};
  const Vec3 u1{1, 0, 0}, v1 = normalize(Vec3{0, 1, -1});
  auto mirror = [](const Vec3& p, const Vec3& c, const Vec3& n) {
    return p - 2 * dot(p - c, n) * n;
  };
  const Vec3 image = mirror(mirror(g.det, c2, g.n2), c1, n1);
  return integrate_disc({0, 0, 2}, {0, 0, -1}, 0.3, [&](const Vec3& y) {
    // The unique two-bounce path from y: along the line to the double image.
    const double D = length(image - y);
    const Vec3 d0 = (image - y) / D;
    const Vec3 p1 = y + (dot(c1 - y, n1) / dot(d0, n1)) * d0;
    if (std::fabs(dot(p1 - c1, u1)) > 0.5 || std::fabs(dot(p1 - c1, v1)) > 0.5) return 0.0;
    const Vec3 d1 = reflect(d0, n1);
    const Vec3 p2 = p1 + (dot(c2 - p1, g.n2) / dot(d1, g.n2)) * d1;
    if (std::fabs(dot(p2 - c2, g.u2)) > 0.5 || std::fabs(dot(p2 - c2, g.v2)) > 0.5) return 0.0;
    const Vec3 d2 = reflect(d1, g.n2);
    const double cos_e = -d0.z, cos_det = -dot(d2, g.det_normal);
    if (cos_e <= 0 || cos_det <= 0) return 0.0;
    // What the two reflections do to unpolarized light: the optics layer's Mueller chain
    // (checked against the field oracle in optics/jones_oracle_test.cpp).
    const Mueller m1 = fresnel_mueller(1.5, -dot(d0, n1)),
                  m2 = fresnel_mueller(1.5, -dot(d1, g.n2));
    double t;
    if (polarized) {
      const Stokes s1 = interact(unpolarized(1, make_frame(d0, {1, 0, 0})), n1, d1, m1);
      t = interact(s1, g.n2, d2, m2).L[0];
    } else {
      t = m1(0, 0) * m2(0, 0);
    }
    return L * t * cos_e * cos_det / (D * D);
  });
}

void check_two_plates(const TwoPlates& g, double expected_ratio, const std::string& name) {
  auto vec = [](const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); };
  const std::string text = fmt::format(R"(
materials: {{glass: {{type: fresnel, ior: 1.5}}}}
surfaces:
  - {{type: rect, center: [0, 0, 0], u: [0.5, 0, 0], v: {}, material: glass}}
  - {{type: rect, center: [0, 2, 0], u: {}, v: {}, material: glass}}
lights: [{{type: disc, center: [0, 0, 2], normal: [0, 0, -1], radius: 0.3, flux: 1000}}]
detectors: [{{name: det, position: {}, normal: {}}}]
simulation: {{seed: 12}}
)",
                                       vec(0.5 * normalize(Vec3{0, 1, -1})), vec(0.5 * g.u2),
                                       vec(0.5 * g.v2), vec(g.det), vec(g.det_normal));
  const SceneFile f = load_scene_text(text, name);
  const double L = f.scene.lights[0].radiance();
  const double pol = two_plate_reference(g, true, L), scalar = two_plate_reference(g, false, L);
  EXPECT_NEAR(pol / scalar, expected_ratio, 0.05 * expected_ratio) << name;
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
    const RunResult r = testing::run_unscaled(f, k, 1500000);
    const DetectorResult& d = r.detectors[0];
    const std::string what = name + " " + estimator_name(k);
    // The reflected part: the detector may also see the light directly.
    Estimate indirect_scalar{d.scalar.mean - d.direct.mean, d.scalar.err};
    expect_matches(d.indirect, pol, what + " polarized");
    expect_matches(indirect_scalar, scalar, what + " scalar");
  }
}

TEST(SpecularPaths, TwoPlatesWithCrossedPlanesOfIncidence) {
  // Rs Rp / ((Rs + Rp) / 2)^2 = 7.790e-4 / 2.524e-3 at exactly 45 degrees.
  check_two_plates(
      {normalize(Vec3{1, -1, 0}), {0, 0, 1}, normalize(Vec3{-1, -1, 0}), {2, 2, 0}, {-1, 0, 0}},
      7.790e-4 / 2.524e-3, "crossed");
}

TEST(SpecularPaths, TwoPlatesWithParallelPlanesOfIncidence) {
  // (Rs^2 + Rp^2) / 2 / ((Rs + Rp) / 2)^2 = 4.269e-3 / 2.524e-3.
  check_two_plates(
      {normalize(Vec3{0, -1, 1}), {1, 0, 0}, normalize(Vec3{0, 1, 1}), {0, 2, 2}, {0, 0, -1}},
      4.269e-3 / 2.524e-3, "parallel");
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The periscope: an isotropic point light, two 45-degree Fresnel plates (n = 1.5) and a
// detector that sees the light only through both (a black wall hides the direct path).
// With no depth key (specular_chain_depth: auto) the setup finds the chain of two plates
// and complete and backward find the light exactly: E_pol = I (R_s^2 + R_p^2) / 2 / d^2 for
// parallel planes of incidence, I R_s R_p / d^2 for crossed ones, E_scalar =
// I ((R_s + R_p) / 2)^2 / d^2 for both, d the unfolded length 4 m; the checks call the
// result exact (every history scores the same). With chains of one the light is out of
// reach.
TEST(SpecularPaths, PeriscopeOfTwoPlatesThroughMirrorImageChains) {
  const double s = 1 / std::sqrt(2.0);
  const FresnelAmplitudes a = fresnel_amplitudes(1.5, s);
  const double I = 1000 / (4 * std::numbers::pi), d2 = 16;
  struct Case {
    const char* plate_b;
    const char* detector;
    const char* wall;
    double pol;
  };
  const Case cases[] = {
      {"center: [1, 0, 1], u: [0, 0.2, 0], v: [0.1414, 0, -0.1414]",
       "position: [1, 0, -1], normal: [0, 0, 1]",
       "center: [0.5, 0, -0.05], u: [0, 1, 0], v: [0, 0, 0.95]",
       0.5 * (a.Rs() * a.Rs() + a.Rp() * a.Rp())},
      {"center: [1, 0, 1], u: [0, 0, 0.2], v: [0.1414, 0.1414, 0]",
       "position: [1, 2, 1], normal: [0, -1, 0]",
       "center: [0.05, 1, 1.5], u: [0.55, 0, 0], v: [0, 0, 1.5]", a.Rs() * a.Rp()},
  };
  for (const Case& c : cases) {
    const std::string text = fmt::format(R"(
materials: {{glass: {{type: fresnel, ior: 1.5}}, black: {{type: lambert, reflectance: 0}}}}
surfaces:
  - {{type: rect, center: [0, 0, 1], u: [0, 0.2, 0], v: [0.1414, 0, -0.1414], material: glass}}
  - {{type: rect, {}, material: glass}}
  - {{type: rect, {}, material: black}}
lights: [{{type: point, position: [0, 0, 2], flux: 1000}}]
detectors: [{{name: d, {}}}]
simulation: {{seed: 2}}
)",
                                         c.plate_b, c.wall, c.detector);
    const SceneFile f = load_scene_text(text, "periscope");
    EXPECT_EQ(f.settings.transport.point_chain_depth, 2);
    EXPECT_EQ(f.settings.transport.specular_chain_depth, 1);  // area lights: one facet
    EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
    for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
      const RunResult r = testing::run(f, k, 2000);
      const DetectorResult& d = r.detectors[0];
      EXPECT_NEAR(d.pol.mean, I * c.pol / d2, 1e-9 * I / d2) << estimator_name(k);
      EXPECT_NEAR(d.scalar.mean, I * std::pow(a.unpolarized(), 2) / d2, 1e-9 * I / d2);
      EXPECT_TRUE(d.checks.exact) << estimator_name(k);
      EXPECT_TRUE(d.checks.passed) << estimator_name(k) << " VOV " << d.checks.vov;
      ASSERT_TRUE(d.diff_checks);
      EXPECT_TRUE(d.diff_checks->exact) << estimator_name(k);
      EXPECT_TRUE(d.diff_checks->passed) << estimator_name(k);
    }
    const SceneFile one =
        load_scene_text(text, "periscope", {{"simulation.specular_chain_depth", "1"}});
    EXPECT_EQ(testing::run(one, EstimatorKind::complete, 2000).detectors[0].pol.mean, 0);
  }
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// Sheets and images composed: a point light above a window pane, a mirror floor below it,
// a detector facing the floor. The light reaches it only through the pane and the mirror:
// E = I T(t) R cos / D^2, D the unfolded distance, T the pane's transmittance at the
// angle t, (T_s + T_p) / 2 polarized and scalar alike (the scalar twin is M00), the mirror
// being polarization-neutral.
TEST(SpecularPaths, LightThroughAPaneSeenInAMirror) {
  const char* text = R"(
materials: {pane: {type: thin_dielectric, ior: 1.52}, chrome: {type: mirror, reflectance: 0.8}}
surfaces:
  - {type: rect, center: [0, 0, 1.5], u: [3, 0, 0], v: [0, 3, 0], material: pane}
  - {type: rect, center: [0, 0, 0], u: [3, 0, 0], v: [0, 3, 0], material: chrome}
lights: [{type: point, position: [0, 0, 2], flux: 1000}]
detectors: [{name: d, position: [1, 0, 1], normal: [0, 0, -1]}]
simulation: {seed: 4, specular_chain_depth: 1}
)";
  // Depth 1: the one image through the mirror alone (auto also follows the light reflected
  // back and forth between the pane's underside and the mirror, which the formula leaves out).
  const SceneFile f = load_scene_text(text, "pane_mirror");
  const double D2 = 10, c = 3 / std::sqrt(10.0), I = 1000 / (4 * std::numbers::pi);
  const FresnelAmplitudes a = fresnel_amplitudes(1.52, c);  // the pane is crossed at t
  auto pane = [](double R) { return (1 - R) / (1 + R); };
  const double t_pol = 0.5 * (pane(a.Rs()) + pane(a.Rp())), t_scalar = t_pol;
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
    const RunResult r = testing::run(f, k, 2000);
    EXPECT_NEAR(r.detectors[0].pol.mean, I * t_pol * 0.8 * c / D2, 1e-9 * I) << estimator_name(k);
    EXPECT_NEAR(r.detectors[0].scalar.mean, I * t_scalar * 0.8 * c / D2, 1e-9 * I);
  }
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// The periscope with a Lambertian disc light (radius 0.05 m, facing down) instead of the
// point: the reference integrates over the disc, each point's light carried through both
// plates by the Fresnel matrices along its own unfolded path.
TEST(SpecularPaths, PeriscopeWithADiscLight) {
  const char* text = R"(
materials: {glass: {type: fresnel, ior: 1.5}, black: {type: lambert, reflectance: 0}}
surfaces:
  - {type: rect, center: [0, 0, 1], u: [0, 0.2, 0], v: [0.1414, 0, -0.1414], material: glass}
  - {type: rect, center: [1, 0, 1], u: [0, 0.2, 0], v: [0.1414, 0, -0.1414], material: glass}
  - {type: rect, center: [0.5, 0, -0.05], u: [0, 1, 0], v: [0, 0, 0.95], material: black}
lights: [{type: disc, center: [0, 0, 2], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors: [{name: d, position: [1, 0, -1], normal: [0, 0, 1]}]
simulation: {seed: 6, specular_chain_depth: 2}
)";
  const SceneFile f = load_scene_text(text, "disc_periscope");
  const Light& light = f.scene.lights[0];
  const Vec3 n = normalize(Vec3{-1, 0, -1}), pa{0, 0, 1}, pb{1, 0, 1}, x{1, 0, -1};
  auto mirror = [&](const Vec3& p, const Vec3& o) { return p - 2 * dot(p - o, n) * n; };
  auto reference = [&](bool polarized) {
    return testing::integrate_disc({0, 0, 2}, {0, 0, -1}, 0.05, [&](const Vec3& y) {
      const Vec3 ya = mirror(y, pa), yab = mirror(ya, pb);
      // The unfolded path x -> plate B -> plate A -> y.
      const Vec3 d1 = normalize(yab - x);
      const Vec3 mb = x + dot(pb - x, n) / dot(d1, n) * d1;
      const Vec3 d2 = normalize(ya - mb);
      const Vec3 ma = mb + dot(pa - mb, n) / dot(d2, n) * d2;
      const Vec3 w0 = normalize(ma - y), w1 = normalize(mb - ma), w2 = normalize(x - mb);
      const double D2 = length_squared(yab - x);
      double t;
      if (polarized) {
        Stokes s = light.emitted(w0, 1);
        s = interact(s, n, w1, fresnel_mueller(1.5, std::fabs(dot(w0, n))));
        s = interact(s, n, w2, fresnel_mueller(1.5, std::fabs(dot(w1, n))));
        t = s.L[0];
      } else {
        t = fresnel_amplitudes(1.5, std::fabs(dot(w0, n))).unpolarized() *
            fresnel_amplitudes(1.5, std::fabs(dot(w1, n))).unpolarized();
      }
      // Radiance times the light's and the detector's cosines over the unfolded distance^2.
      return light.radiance() * t * dot(w0, light.normal) * -w2.z / D2;
    });
  };
  const double pol = reference(true), scalar = reference(false);
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
    const RunResult r = testing::run(f, k, 20000);
    const DetectorResult& d = r.detectors[0];
    EXPECT_NEAR(d.pol.mean, pol, 4 * d.pol.err + 1e-6 * pol) << estimator_name(k);
    EXPECT_NEAR(d.scalar.mean, scalar, 4 * d.scalar.err + 1e-6 * scalar) << estimator_name(k);
    EXPECT_LT(d.pol.err, 0.01 * pol);
    EXPECT_GT(pol / scalar, 1.5);  // parallel planes: polarization raises it by about 69 %
  }
  // With no depth key the setup finds that the light's chains end after both plates and
  // connects area lights through chains of two as well.
  const SceneFile by_default =
      load_scene_text(text, "disc_periscope", {{"simulation.specular_chain_depth", "auto"}});
  EXPECT_EQ(by_default.settings.transport.specular_chain_depth, 2);
  for (EstimatorKind k : {EstimatorKind::complete, EstimatorKind::backward}) {
    const DetectorResult d = testing::run(by_default, k, 20000).detectors[0];
    EXPECT_NEAR(d.pol.mean, pol, 4 * d.pol.err + 1e-6 * pol) << estimator_name(k);
    EXPECT_NEAR(d.scalar.mean, scalar, 4 * d.scalar.err + 1e-6 * scalar) << estimator_name(k);
    EXPECT_LT(d.pol.err, 0.01 * pol) << estimator_name(k);
  }
}

}  // namespace
}  // namespace stokeslux

namespace stokeslux {
namespace {

// A room lit only through a mirror: a point light in a black cup open to the mirror
// ceiling, so every path's light has met the mirror. The walks find it by mirror images at
// every vertex, past the first vertex by a Russian roulette of their own
// (BackwardWalker::walk); the forward paths of complete's local part need no images for the
// light that reaches the detectors after two diffuse reflections or more. The two must
// agree, polarized, scalar and dE.
TEST(SpecularPaths, ARoomLitThroughAMirrorAgreesAcrossEstimators) {
  const char* text = R"(
materials:
  wall: {type: lambert, reflectance: 0.6}
  floor: {type: lambert, reflectance: 0.3}
  chrome: {type: rough_fresnel, ior: aluminium, roughness: 0}
  black: {type: lambert, reflectance: 0}
surfaces:
  - {type: rect, center: [1.5, 1.5, 0], u: [1.5, 0, 0], v: [0, 1.5, 0], material: floor}
  - {type: rect, center: [1.5, 1.5, 2.5], u: [0, 1.5, 0], v: [1.5, 0, 0], material: chrome}
  - {type: rect, center: [1.5, 0, 1.25], u: [0, 0, 1.25], v: [1.5, 0, 0], material: wall}
  - {type: rect, center: [1.5, 3, 1.25], u: [1.5, 0, 0], v: [0, 0, 1.25], material: wall}
  - {type: rect, center: [0, 1.5, 1.25], u: [0, 1.5, 0], v: [0, 0, 1.25], material: wall}
  - {type: rect, center: [3, 1.5, 1.25], u: [0, 0, 1.25], v: [0, 1.5, 0], material: wall}
  - {type: rect, center: [1.5, 1.5, 1.4], u: [0.1, 0, 0], v: [0, 0.1, 0], material: black}
  - {type: rect, center: [1.4, 1.5, 1.5], u: [0, 0.1, 0], v: [0, 0, 0.1], material: black}
  - {type: rect, center: [1.6, 1.5, 1.5], u: [0, 0.1, 0], v: [0, 0, 0.1], material: black}
  - {type: rect, center: [1.5, 1.4, 1.5], u: [0.1, 0, 0], v: [0, 0, 0.1], material: black}
  - {type: rect, center: [1.5, 1.6, 1.5], u: [0.1, 0, 0], v: [0, 0, 0.1], material: black}
lights: [{type: point, position: [1.5, 1.5, 1.45], flux: 1000}]
detectors:
  - {name: floor, position: [0.7, 0.8, 0.01], normal: [0, 0, 1]}
  - {name: wall, position: [2.99, 2.2, 1.0], normal: [-1, 0, 0]}
  - {name: corner, position: [0.2, 2.8, 0.5], normal: [0.7071, -0.7071, 0]}
simulation: {seed: 4, polarization: both}
)";
  const SceneFile f = load_scene_text(text, "mirror-lit");
  const RunResult back = testing::run(f, EstimatorKind::backward, 20000);
  const RunResult complete = testing::run(f, EstimatorKind::complete, 20000);
  testing::expect_agreement(back, complete, "backward and complete");
  for (std::size_t i = 0; i < back.detectors.size(); ++i) {
    const DetectorResult& d = back.detectors[i];
    EXPECT_GT(d.pol.mean, 1) << i;  // lit, by a few tens of lux
    EXPECT_LT(d.pol.err, 0.05 * d.pol.mean) << i;
    EXPECT_LT(complete.detectors[i].pol.err, 0.05 * complete.detectors[i].pol.mean) << i;
  }
}

// A chain's own roulette (BackwardWalker::connect_chain): a luminance detector looks at a
// white wall lit by a point light directly and through its image in a glass floor; with one
// vertex (max_bounces 1) the luminance is rho / pi (E_direct + R E_image) exactly, where
// the image brings under a tenth of the direct light, so its chain is traced with the chance
// u / (0.1 d), weighted by the inverse. The mean must be the formula's (without the weight
// it falls short by 1.3 %, over 300 of its errors), the error must come from that roulette
// alone and stay within its bound, 0.1 d u per history.
TEST(SpecularPaths, AChainsRouletteKeepsItsImagesLight) {
  const char* text = R"(
materials:
  white: {type: lambert, reflectance: 0.5}
  glass: {type: fresnel, ior: 1.5}
surfaces:
  - {type: rect, center: [1, 0, 0], u: [3, 0, 0], v: [0, 3, 0], material: glass}
  - {type: rect, center: [2, 0, 1.5], u: [0, 0, 1.5], v: [0, 3, 0], material: white}
lights: [{type: point, position: [0, 0, 1], flux: 1000}]
detectors:
  - {type: luminance, name: wall, position: [0.5, 0, 1.5], direction: [1, 0, -0.25]}
simulation: {seed: 8, polarization: both, max_bounces: 1}
)";
  const SceneFile f = load_scene_text(text, "image-roulette");
  const int n = 20000;  // in every build: the variance per history below needs n
  const RunResult r = testing::run_unscaled(f, EstimatorKind::backward, n);
  const double I = 1000 / (4 * std::numbers::pi);
  const Vec3 x{2, 0, 1.125}, light{0, 0, 1}, image{0, 0, -1};
  const Vec3 d = x - light, D = x - image;
  const double e_direct = I * (2 / length(d)) / length_squared(d);
  const double cos_floor = 2.125 / length(D);
  const double e_image =
      fresnel_amplitudes(1.5, cos_floor).unpolarized() * I * (2 / length(D)) / length_squared(D);
  ASSERT_LT(e_image, 0.1 * e_direct);  // the chain is in its roulette
  const double l_direct = 0.5 / std::numbers::pi * e_direct,
               l_image = 0.5 / std::numbers::pi * e_image;
  const Estimate& pol = r.detectors[0].pol;
  const Estimate& scalar = r.detectors[0].scalar;
  for (const Estimate* e : {&pol, &scalar}) {
    EXPECT_NEAR(e->mean, l_direct + l_image, 4 * e->err);
    EXPECT_NEAR(e->mean, l_direct + l_image, 0.005 * l_direct);  // absolute sanity bound
    EXPECT_GT(e->err, 0);                                        // the roulette is what varies
    // Its variance per history, l_image^2 (1 / p - 1) with p = l_image / (0.1 l_direct),
    // against the bound; the sample variance of 20,000 histories to a few per cent.
    const double var = e->err * e->err * n;
    EXPECT_NEAR(var, l_image * (0.1 * l_direct - l_image), 0.15 * l_image * 0.1 * l_direct);
    EXPECT_LT(var, 1.15 * 0.1 * l_direct * l_image);
  }
}

// A pinhole's view splits at a pane (BackwardWalker::walk, WalkStateT::delta_splits): a
// luminance detector looks through a thin pane at a lamp's face behind it and sees another
// in the pane's reflection, L = T L_behind + R L_front with the pane's own T and R. Both
// lobes are followed with their whole weights, so every history finds the same: the mean
// is the formula's to rounding and its error nothing (chosen by albedo it would scatter,
// the reflection taken 8 % of the time).
TEST(SpecularPaths, APinholeSplitsItsViewAtAPane) {
  const char* text = R"(
materials: {pane: {type: thin_dielectric, ior: 1.52, absorptance: 0.02}}
surfaces: [{type: rect, center: [1, 0, 0], u: [0, 2, 0], v: [0, 0, 2], material: pane}]
lights:
  - {type: rect, center: [2, 0, 0], u: [0, 0, 3], v: [0, 3, 0], flux: 1000}
  - {type: rect, center: [-1, 0, 0], u: [0, 3, 0], v: [0, 0, 3], flux: 300}
detectors:
  - {type: luminance, name: pane, position: [0, 0, 0], direction: [1, 0, 0.3]}
simulation: {seed: 2, polarization: both}
)";
  const SceneFile f = load_scene_text(text, "pane-view");
  const RunResult r = testing::run(f, EstimatorKind::backward, 2000);
  const Vec3 d = normalize(Vec3{1, 0, 0.3});
  const Material& pane = f.scene.materials[0];
  const SurfaceFrame sf = SurfaceFrame::from_normal({-1, 0, 0});
  const double R = pane.delta_reflection(sf, {d.x, d.y, -d.z}).scalar;  // from the front lamp
  const double T = pane.null_transmission(sf, d).scalar;
  ASSERT_GT(R, 0.05);
  ASSERT_LT(R, 0.2);
  const double expected = T * f.scene.lights[0].radiance() + R * f.scene.lights[1].radiance();
  for (const Estimate* e : {&r.detectors[0].pol, &r.detectors[0].scalar}) {
    EXPECT_NEAR(e->mean, expected, 1e-9 * expected);
    EXPECT_LT(e->err, 1e-9 * expected);
  }
}

}  // namespace
}  // namespace stokeslux
