// Discomfort glare: the UGR of glare observers (scene/glare.h) against the CIE 117 formula
// evaluated here from the room's geometry, with the background from the transport.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "io/input_error.h"
#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

using testing::run;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180 / kPi;

// A 6 m x 6 m x 3 m room, four 0.3 m square ceiling panels of 1000 lm each (luminance
// 1000 / (pi 0.09) cd/m^2), an eye at 1.2 m near the south wall looking north.
constexpr double kCeiling = 2.999, kEyeZ = 1.2, kEyeY = 0.5, kHalf = 0.15;
const double kPanels[4][2] = {{2, 2}, {4, 2}, {2, 4}, {4, 4}};

std::string glare_room(const std::string& view = "[0, 1, 0]", const std::string& extra = "") {
  std::string s = R"(
materials:
  wall: {type: lambert, reflectance: 0.5}
surfaces:
  - {type: box, min: [0, 0, 0], max: [6, 6, 3], material: wall, facing: inward}
)" + extra + "lights:\n";
  for (const auto& p : kPanels)
    s += fmt::format(
        "  - {{type: rect, center: [{}, {}, {}], u: [0, {}, 0], v: [{}, 0, 0], flux: 1000}}\n",
        p[0], p[1], kCeiling, kHalf, kHalf);
  s += fmt::format(R"(detectors:
  - {{type: glare, name: eye, position: [3, {}, {}], direction: {}}}
simulation: {{histories: 20000, seed: 3, estimator: complete, polarization: both}}
)",
                   kEyeY, kEyeZ, view);
  return s;
}

// CIE 117's position index in the handbook's geometry: a source H above the eye, R ahead
// along the line of sight and T to the side.
double guth(double H, double R, double T) {
  const double sigma = std::atan2(std::hypot(H, T), R) * kDeg;
  const double tau = std::atan2(T, H) * kDeg;
  return std::exp((35.2 - 0.31889 * tau - 1.22 * std::exp(-2 * tau / 9)) * 1e-3 * sigma +
                  (21 + 0.26667 * tau - 0.002963 * tau * tau) * 1e-5 * sigma * sigma);
}

TEST(Glare, UgrOfFourLuminairesOfKnownLuminanceIsTheCie117Formula) {
  const SceneFile f = load_scene_text(glare_room(), "glare_room");
  ASSERT_EQ(f.scene.observers.size(), 1u);
  const RunResult r = run(f);
  ASSERT_EQ(r.glare.size(), 1u);
  const GlareResult& g = r.glare[0];
  const DetectorResult& eye = r.detectors[g.detector];

  // The formula, term by term, from the panels' luminance and geometry.
  const double L = 1000 / (kPi * 4 * kHalf * kHalf);
  double sum = 0;
  ASSERT_EQ(g.view.sources.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const double H = kCeiling - kEyeZ, R = kPanels[i][1] - kEyeY, T = std::fabs(kPanels[i][0] - 3);
    const double d = std::sqrt(H * H + R * R + T * T);
    const double omega = 4 * kHalf * kHalf * (H / d) / (d * d);
    const double p = guth(H, R, T);
    const GlareSource& s = g.view.sources[i];
    EXPECT_EQ(s.seen, GlareSource::Seen::counted) << i;
    EXPECT_NEAR(s.luminance, L, 1e-9 * L) << i;
    EXPECT_NEAR(s.solid_angle, omega, 1e-12) << i;
    EXPECT_NEAR(s.position_index, p, 1e-9 * p) << i;
    sum += L * L * omega / (p * p);
  }
  EXPECT_NEAR(g.view.sum, sum, 1e-9 * sum);
  // The background: the eye's indirect illuminance over pi.
  ASSERT_GT(eye.indirect.mean, 0);
  const double Lb = eye.indirect.mean / kPi;
  EXPECT_NEAR(g.background.mean, Lb, 1e-12 * Lb);
  const double ugr = 8 * std::log10(0.25 / Lb * sum);
  EXPECT_NEAR(g.ugr.mean, ugr, 1e-9);
  EXPECT_NEAR(g.ugr.err, 8 / std::log(10.0) * eye.indirect.err / eye.indirect.mean, 1e-12);
  EXPECT_GT(g.ugr.err, 0);
  EXPECT_LT(g.ugr.err, 0.1);
  EXPECT_GT(ugr, 5);  // sanity: panels of 3,500 cd/m^2 in a grey room
  EXPECT_LT(ugr, 30);

  // The background from another estimator: the same rating within 4 standard errors.
  SceneFile fb = f;
  fb.settings.estimator = EstimatorKind::backward;
  fb.settings.histories = 4000;
  const RunResult b = run(fb);
  EXPECT_NEAR(b.glare[0].ugr.mean, g.ugr.mean, 4 * std::hypot(b.glare[0].ugr.err, g.ugr.err));
  EXPECT_NEAR(b.glare[0].view.sum, sum, 1e-9 * sum);
}

TEST(Glare, LuminairesBehindTheEyeOrHiddenAddNothing) {
  // Looking south, every panel is behind the eye: nothing glares, UGR is not defined.
  RunResult r =
      run(load_scene_text(glare_room("[0, -1, 0]"), "away"), EstimatorKind::complete, 500);
  for (const GlareSource& s : r.glare[0].view.sources)
    EXPECT_EQ(s.seen, GlareSource::Seen::behind_eye);
  EXPECT_EQ(r.glare[0].view.sum, 0);
  EXPECT_TRUE(std::isnan(r.glare[0].ugr.mean));
  // A screen between the eye and the two near panels hides them.
  const std::string screen =
      "  - {type: rect, center: [3, 1, 2], u: [2.9, 0, 0], v: [0, 0, 0.5], material: wall}\n";
  r = run(load_scene_text(glare_room("[0, 1, 0]", screen), "screen"), EstimatorKind::complete, 500);
  const auto& src = r.glare[0].view.sources;
  EXPECT_EQ(src[0].seen, GlareSource::Seen::hidden);
  EXPECT_EQ(src[1].seen, GlareSource::Seen::hidden);
  EXPECT_EQ(src[2].seen, GlareSource::Seen::counted);
  EXPECT_NEAR(r.glare[0].view.sum, src[2].term + src[3].term, 1e-12 * r.glare[0].view.sum);
}

TEST(Glare, APointLikeLightsLuminanceIsItsIntensityOverItsProjectedOpening) {
  // An isotropic point of 1000 lm with a round opening of 0.2 m facing down, 2 m ahead
  // and 1.5 m above the eye: L = (1000 / 4 pi) / (pi 0.01 cos gamma).
  const std::string text = R"(
surfaces: []
lights:
  - {type: point, position: [0, 2, 2.7], flux: 1000, opening: {diameter: 0.2}}
detectors:
  - {type: glare, name: eye, position: [0, 0, 1.2], direction: [0, 1, 0]}
simulation: {histories: 200, estimator: backward}
)";
  const SceneFile f = load_scene_text(text, "point");
  const GlareView v = glare_view(f.scene, f.scene.observers[0]);
  const double d = std::hypot(2.0, 1.5), cos_gamma = 1.5 / d;
  const double area = kPi * 0.01 * cos_gamma;
  EXPECT_NEAR(v.sources[0].luminance, 1000 / (4 * kPi) / area, 1e-9);
  EXPECT_NEAR(v.sources[0].solid_angle, area / (d * d), 1e-12);
  // Nothing reflects: no background, so no rating (and the run says so, not a number).
  const RunResult r = run(f);
  EXPECT_TRUE(std::isnan(r.glare[0].ugr.mean));
}

TEST(Glare, AnObserverNeedsEveryPointLikeLightsOpeningAndAView) {
  const std::string base = R"(
lights:
  - {type: point, position: [0, 2, 2.7], flux: 1000}
detectors:
  - {type: glare, name: eye, position: [0, 0, 1.2], direction: DIR}
)";
  try {
    load_scene_text(testing::replaced(base, "DIR", "[0, 1, 0]"), "s.yaml");
    FAIL() << "a point light without an opening was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("opening"), std::string::npos) << e.what();
  }
  try {
    load_scene_text(testing::replaced(base, "DIR", "[0, 0, -1]"), "s.yaml");
    FAIL() << "a vertical view without an up was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("up"), std::string::npos) << e.what();
  }
  // Without observers an opening is not needed.
  EXPECT_NO_THROW(
      load_scene_text("lights: [{type: point, position: [0, 0, 1], flux: 1}]\n"
                      "detectors: [{position: [0, 0, 0], normal: [0, 0, 1]}]\n",
                      "s.yaml"));
}

}  // namespace
}  // namespace stokeslux
