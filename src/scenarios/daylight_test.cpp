// Daylight (issue: the sun and a polarized sky through windows): skies and the sun against
// analytic references, through every estimator that sees them.
//  - Unobstructed horizontal illuminance: a uniform sky of luminance L gives pi L, the
//    CIE overcast sky 7 pi / 9 L_z, each CIE general sky its ratio E / L_z (the standard's
//    formulas integrated here), the sun E_n sin(altitude).
//  - Luminance detectors looking at the sky read its luminance.
//  - A point under a rectangular opening in the roof of a closed black box, under a uniform
//    sky: E = L pi F, F the configuration factor of the opening; with a thin pane in the
//    opening, L times the integral of its angular transmittance over the opening
//    (polarized: the mean of the s and p transmittances of the pane; scalar: the pane's
//    series of unpolarized reflectances).
//  - A clear, polarized sky and the sun through a pane: every estimator agrees.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "io/results_json.h"
#include "scenarios/test_scenes.h"
#include "scene/sky_reference.h"

namespace stokeslux {
namespace {

using namespace testing;
constexpr double kPi = std::numbers::pi;

const EstimatorKind kEstimators[] = {EstimatorKind::local, EstimatorKind::complete,
                                     EstimatorKind::backward};

SceneFile open_sky(const std::string& lights) {
  return load_scene_text("lights:\n" + lights +
                             "\ndetectors:\n"
                             "  - {name: up, position: [0, 0, 0], normal: [0, 0, 1]}\n"
                             "simulation: {histories: 4000, seed: 5, polarization: both}\n",
                         "open_sky");
}

void expect_horizontal(const std::string& lights, double expected, const std::string& what) {
  const SceneFile f = open_sky(lights);
  for (EstimatorKind k : kEstimators) {
    const Estimate e = run(f, k, 6000).detectors[0].pol;
    EXPECT_NEAR(e.mean, expected, 4 * e.err) << what << ", " << estimator_name(k);
    EXPECT_NEAR(e.mean, expected, 0.03 * expected) << what << ", " << estimator_name(k);
    EXPECT_GT(e.err, 0) << what;
  }
}

TEST(Daylight, UnobstructedHorizontalIlluminanceOfEverySkyAndTheSun) {
  expect_horizontal("  - {type: sky, model: uniform, zenith_luminance: 1000}", kPi * 1000,
                    "uniform");
  expect_horizontal("  - {type: sky, model: cie_overcast, zenith_luminance: 1000}",
                    7 * kPi / 9 * 1000, "cie_overcast");
  for (int type = 1; type <= 15; ++type)
    expect_horizontal("  - {type: sky, model: cie_general, cie_type: " + std::to_string(type) +
                          ", sun: {azimuth: 180, altitude: 40}, zenith_luminance: 1000}",
                      1000 * general_sky_ratio(type, 40), "cie_general " + std::to_string(type));
  expect_horizontal(
      "  - {type: sun, position: {azimuth: 120, altitude: 35}, direct_normal_illuminance: 80000}",
      80000 * std::sin(35 * kPi / 180), "sun");
  // The direct estimator's disc detector under a uniform sky (no gradient to bias it).
  const Estimate d = run(open_sky("  - {type: sky, model: uniform, zenith_luminance: 1000}"),
                         EstimatorKind::direct, 20000)
                         .detectors[0]
                         .pol;
  EXPECT_NEAR(d.mean, kPi * 1000, 4 * d.err);
}

TEST(Daylight, TheSunIsPlacedFromTheDateTheTimeAndTheZone) {
  // Longyearbyen, 15 June 2010, 11:30 in Europe/Oslo (CEST, 09:30 UTC): NREL's SPA gives
  // azimuth 155.483089 and zenith angle 55.833654 degrees. A scene whose north is -x and
  // whose up is +y sees the sun in its own axes.
  const SceneFile f = load_scene_text(
      "lights:\n  - {type: sun, north: [-1, 0, 0], up: [0, 1, 0], direct_normal_illuminance: "
      "1000, position: {latitude: 78.22, longitude: 15.65, date: 2010-06-15, time: \"11:30\", "
      "timezone: Europe/Oslo}}\n"
      "detectors:\n  - {name: d, position: [0, 0, 0], normal: [0, 1, 0]}\n",
      "longyearbyen");
  const Vec3 d = f.scene.lights[0].sun_direction;
  const Vec3 north{-1, 0, 0}, up{0, 1, 0}, east = cross(north, up);
  const double alt = std::asin(dot(d, up)) * 180 / kPi;
  const double az = std::atan2(dot(d, east), dot(d, north)) * 180 / kPi;
  EXPECT_NEAR(alt, 90 - 55.833654, 0.05);
  EXPECT_NEAR(std::remainder(az - 155.483089, 360.0), 0, 0.05);
  // The same moment written with the offset CEST has, in hours and as ISO 8601 writes it.
  for (const char* zone : {"2", "\"+02:00\"", "\"+0200\""}) {
    std::string text =
        "lights:\n  - {type: sun, north: [-1, 0, 0], up: [0, 1, 0], "
        "direct_normal_illuminance: 1000, position: {latitude: 78.22, longitude: "
        "15.65, date: 2010-06-15, time: \"11:30\", timezone: ZONE}}\n"
        "detectors:\n  - {name: d, position: [0, 0, 0], normal: [0, 1, 0]}\n";
    text.replace(text.find("ZONE"), 4, zone);
    const Vec3 e = load_scene_text(text, "offset").scene.lights[0].sun_direction;
    EXPECT_NEAR(length(e - d), 0, 1e-12) << zone;
  }
}

TEST(Daylight, LuminanceDetectorsReadTheSkysLuminance) {
  // A clear sky; pinholes looking up at several directions (backward: one walk each, which
  // leaves the scene at once and reads the sky there).
  const Vec3 sun = towards(180, 30);
  std::string dets;
  const double dirs[][2] = {{0, 90}, {180, 35}, {90, 10}, {300, 60}};
  for (const auto& d : dirs) {
    const Vec3 w = towards(d[0], d[1]);
    dets += fmt::format(
        "  - {{type: luminance, name: l{}, position: [0, 0, 0], direction: "
        "[{:.17g}, {:.17g}, {:.17g}]}}\n",
        dets.size(), w.x, w.y, w.z);
  }
  const SceneFile f = load_scene_text(
      "lights:\n  - {type: sky, model: cie_general, cie_type: 12, sun: {azimuth: 180, altitude: "
      "30}, zenith_luminance: 4000}\ndetectors:\n" +
          dets +
          "simulation: {histories: 1024, seed: 2, polarization: both, estimator: backward}\n",
      "pinholes");
  const RunResult r = run(f, EstimatorKind::backward, 1024);
  for (std::size_t i = 0; i < std::size(dirs); ++i) {
    const double expected = 4000 * general_sky_relative(12, towards(dirs[i][0], dirs[i][1]), sun);
    EXPECT_NEAR(r.detectors[i].pol.mean, expected, 1e-9 * expected) << i;
    EXPECT_NEAR(r.detectors[i].scalar.mean, expected, 1e-9 * expected) << i;
  }
}

TEST(Daylight, ACameraSeesTheSkysRayleighPolarization) {
  // A clear sky (the sun due south, 30 degrees up, dop_max 0.75); a one-pixel camera with a
  // field of 0.2 degrees looks at one sky direction after another. Its pixel reads the
  // Stokes vector in the camera's frame (x: the image's right, the light travelling
  // towards the camera): the degree dop_max sin^2 g / (1 + cos^2 g) and the field along
  // sun x w, projected into that frame (the formula, not the sky's code).
  const Vec3 sun = towards(180, 30);
  const double dirs[][2] = {{90, 20}, {0, 45}, {250, 10}, {135, 60}};
  for (const auto& d : dirs) {
    const Vec3 w = towards(d[0], d[1]);
    const SceneFile f = load_scene_text(
        fmt::format("lights:\n  - {{type: sky, model: cie_general, cie_type: 12, sun: {{azimuth: "
                    "180, altitude: 30}}, zenith_luminance: 4000}}\ndetectors:\n"
                    "  - {{type: camera, name: c, position: [0, 0, 0], look_at: [{:.17g}, "
                    "{:.17g}, {:.17g}], fov: 0.2, width: 1, height: 1, samples: 16}}\n"
                    "simulation: {{seed: 4, polarization: both, estimator: backward}}\n",
                    w.x, w.y, w.z),
        "camera_sky");
    const RunResult r = run(f, EstimatorKind::backward, 1);
    ASSERT_EQ(r.cameras.size(), 1u);
    const CameraResult& c = r.cameras[0];
    const double L = 4000 * general_sky_relative(12, w, sun);
    const double g = std::acos(dot(w, sun));
    const double p = 0.75 * std::sin(g) * std::sin(g) / (1 + std::cos(g) * std::cos(g));
    const Frame frame = f.scene.cameras[0].pixel_frame(w);
    const Vec3 e = normalize(cross(sun, w));
    const double psi = std::atan2(dot(e, frame.y()), dot(e, frame.ref));
    const std::string what = fmt::format("azimuth {} altitude {}", d[0], d[1]);
    // The pixel spans 0.2 degrees of sky: its values are averages over that.
    EXPECT_NEAR(c.stokes[0][0].mean, L, 2e-3 * L) << what;
    EXPECT_NEAR(c.stokes[1][0].mean, p * L * std::cos(2 * psi), 3e-3 * L) << what;
    EXPECT_NEAR(c.stokes[2][0].mean, p * L * std::sin(2 * psi), 3e-3 * L) << what;
    EXPECT_NEAR(c.stokes[3][0].mean, 0, 1e-9 * L) << what;
    EXPECT_NEAR(c.scalar[0].mean, L, 2e-3 * L) << what;
  }
}

// A closed black box 2 x 2 x 1 m with an a x b opening centred in its roof, a detector at
// the floor's centre (then `more_detectors`, YAML list entries); `pane`: the opening holds
// a thin pane of n = 1.52.
std::string box_with_opening(double a, double b, bool pane,
                             const std::string& more_detectors = "") {
  const double x0 = 1 - a / 2, x1 = 1 + a / 2, y0 = 1 - b / 2, y1 = 1 + b / 2;
  std::string s =
      "materials:\n  black: {type: lambert, reflectance: 0}\n"
      "  pane: {type: thin_dielectric, ior: 1.52}\n"
      "surfaces:\n"
      "  - {type: rect, center: [1, 1, 0], u: [1, 0, 0], v: [0, 1, 0], material: black}\n"
      "  - {type: rect, center: [0, 1, 0.5], u: [0, 1, 0], v: [0, 0, 0.5], material: black}\n"
      "  - {type: rect, center: [2, 1, 0.5], u: [0, 0, 0.5], v: [0, 1, 0], material: black}\n"
      "  - {type: rect, center: [1, 0, 0.5], u: [0, 0, 0.5], v: [1, 0, 0], material: black}\n"
      "  - {type: rect, center: [1, 2, 0.5], u: [1, 0, 0], v: [0, 0, 0.5], material: black}\n";
  // The roof around the opening: four strips, facing down.
  const auto roof = [&](double xa, double xb, double ya, double yb, const char* m) {
    return fmt::format(
        "  - {{type: rect, center: [{}, {}, 1], u: [0, {}, 0], v: [{}, 0, 0], material: {}}}\n",
        (xa + xb) / 2, (ya + yb) / 2, (yb - ya) / 2, (xb - xa) / 2, m);
  };
  s += roof(0, 2, 0, y0, "black") + roof(0, 2, y1, 2, "black") + roof(0, x0, y0, y1, "black") +
       roof(x1, 2, y0, y1, "black");
  if (pane) s += roof(x0, x1, y0, y1, "pane");
  s += "lights:\n  - {type: sky, model: uniform, zenith_luminance: 1000}\n"
       "detectors:\n  - {name: below, position: [1, 1, 0], normal: [0, 0, 1]}\n" +
       more_detectors + "simulation: {seed: 3, polarization: both}\n";
  return s;
}

// The configuration factor from a point to a parallel rectangle of sides a, b at height h
// whose corner lies above the point.
double corner_factor(double a, double b, double h) {
  const double x = a / h, y = b / h;
  const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
  return (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy)) / (2 * kPi);
}

// The opening of box_with_opening(a, b, false) declared as a portal (scene/portals.h).
std::string opening_portal(double a, double b) {
  return fmt::format(
      "  - {{type: rect, center: [1, 1, 1], u: [0, {}, 0], v: [{}, 0, 0], portal: true}}\n", b / 2,
      a / 2);
}

std::string with_surfaces(std::string text, const std::string& more) {
  return replaced(text, "lights:\n", more + "lights:\n");
}

TEST(Daylight, AnOpeningInABlackBoxGivesItsConfigurationFactor) {
  // Without a portal (histories start on the whole bounding disc, next-event estimation
  // draws from the whole sky) and with the opening declared one.
  const double a = 0.8, b = 0.5;
  const double expected = 1000 * kPi * 4 * corner_factor(a / 2, b / 2, 1);
  const SceneFile plain = load_scene_text(box_with_opening(a, b, false), "opening");
  const SceneFile portal =
      load_scene_text(with_surfaces(box_with_opening(a, b, false), opening_portal(a, b)), "portal");
  ASSERT_TRUE(plain.scene.portals.empty());
  ASSERT_EQ(portal.scene.portals.portals().size(), 1u);
  for (EstimatorKind k : kEstimators) {
    const DetectorResult d = run(plain, k, 20000).detectors[0];
    const DetectorResult p = run(portal, k, 20000).detectors[0];
    for (const DetectorResult* r : {&d, &p}) {
      const std::string what =
          std::string(estimator_name(k)) + (r == &p ? " with the portal" : " without");
      EXPECT_NEAR(r->pol.mean, expected, 4 * r->pol.err) << what;
      EXPECT_NEAR(r->pol.mean, expected, 0.05 * expected) << what;
      EXPECT_EQ(r->diff.mean, 0) << what;  // unpolarized sky, nothing in the way
    }
    // The point of portals: the opening sees 7 % of the sky's weight, and every sample
    // (but the portal-blind tenth) now goes through it.
    EXPECT_LT(p.pol.err, 0.5 * d.pol.err) << estimator_name(k);
  }
}

TEST(Daylight, AMisplacedPortalBiasesNothing) {
  // Portals that let no light in (one on the floor, an opening in the middle of a black
  // wall) and a detector outside on the roof, which sees the whole sky (E = pi L): the
  // mixture with the portal-blind samples keeps every estimate right.
  const double a = 0.8, b = 0.5;
  const double expected = 1000 * kPi * 4 * corner_factor(a / 2, b / 2, 1);
  std::string text = box_with_opening(
      a, b, false, "  - {name: roof, position: [0.3, 0.3, 1.001], normal: [0, 0, 1]}\n");
  text = with_surfaces(
      text,
      "  - {type: rect, center: [1, 1, 0.001], u: [0.3, 0, 0], v: [0, 0.3, 0], portal: true}\n"
      "  - {type: rect, center: [0, 1, 0.5], u: [0, 0.2, 0], v: [0, 0, 0.2], portal: true}\n");
  const SceneFile f = load_scene_text(text, "misplaced");
  ASSERT_EQ(f.scene.portals.portals().size(), 2u);
  for (EstimatorKind k : kEstimators) {
    // Portals in the wrong place cost precision: only the portal-blind tenth of the samples
    // finds the opening (the error is sqrt(10) times that without portals): more
    // histories, and a wider sanity bound.
    const RunResult r = run(f, k, 80000);
    const DetectorResult& below = r.detectors[0];
    const DetectorResult& roof = r.detectors[1];
    EXPECT_NEAR(below.pol.mean, expected, 4 * below.pol.err) << estimator_name(k);
    EXPECT_NEAR(below.pol.mean, expected, 0.25 * expected) << estimator_name(k);
    if (k == EstimatorKind::direct) continue;  // its detectors have area: half of it overhangs
    EXPECT_NEAR(roof.pol.mean, kPi * 1000, 4 * roof.pol.err) << estimator_name(k);
    EXPECT_NEAR(roof.pol.mean, kPi * 1000, 0.05 * kPi * 1000) << estimator_name(k);
  }
}

TEST(Daylight, APaneInTheOpeningPassesItsAngularTransmittance) {
  const double a = 0.8, b = 0.5, n = 1.52;
  // Fresnel at the air-glass interface, the pane's incoherent series (no absorption).
  const auto pane = [&](double cos_i, bool polarized) {
    const double sin_t = std::sqrt(1 - cos_i * cos_i) / n, cos_t = std::sqrt(1 - sin_t * sin_t);
    const double rs = std::pow((cos_i - n * cos_t) / (cos_i + n * cos_t), 2);
    const double rp = std::pow((n * cos_i - cos_t) / (n * cos_i + cos_t), 2);
    const auto series = [](double r) { return (1 - r) / (1 + r); };
    (void)polarized;  // the scalar twin is M00: the same for unpolarized skylight
    return (series(rs) + series(rp)) / 2;
  };
  // E = L integral of T cos^2 / r^2 over the opening (h = 1: cos = 1 / r).
  double pol = 0, scalar = 0;
  const int m = 400;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double x = ((i + 0.5) / m - 0.5) * a, y = ((j + 0.5) / m - 0.5) * b;
      const double r2 = x * x + y * y + 1, c = 1 / std::sqrt(r2);
      const double g = c * c / r2 * (a / m) * (b / m);
      pol += pane(c, true) * g;
      scalar += pane(c, false) * g;
    }
  pol *= 1000;
  scalar *= 1000;
  // An unpolarized sky through one pane: a polarization-blind program (its pane the M00 of
  // the pane's Mueller matrix, as Radiance's glass) computes the same, and dE is round-off.
  ASSERT_EQ(pol, scalar);
  // The pane is a portal unless it says no (scene/portals.h): both give the integral.
  const SceneFile f = load_scene_text(box_with_opening(a, b, true), "pane");
  const SceneFile no = load_scene_text(
      replaced(box_with_opening(a, b, true), "material: pane}", "material: pane, portal: false}"),
      "pane without portal");
  ASSERT_EQ(f.scene.portals.portals().size(), 1u);
  ASSERT_TRUE(no.scene.portals.empty());
  for (EstimatorKind k : kEstimators)
    for (const SceneFile* s : {&f, &no}) {
      const std::string what =
          std::string(estimator_name(k)) + (s == &f ? " with the portal" : " without");
      const DetectorResult d = run(*s, k, 20000).detectors[0];
      EXPECT_NEAR(d.pol.mean, pol, 4 * d.pol.err) << what;
      EXPECT_NEAR(d.scalar.mean, scalar, 4 * d.scalar.err) << what;
      EXPECT_NEAR(d.diff.mean, 0, 1e-9 * pol) << what;
      EXPECT_NEAR(d.pol.mean, pol, 0.05 * pol) << what;
    }
}

TEST(Daylight, GridsUnderASkyAloneReportTheirDaylightFactors) {
  // The glazed box with a 3 x 3 grid on its floor: DF = 100 E / (pi L) from the run's own
  // E (the uniform sky's unobstructed horizontal illuminance is pi L), in the results, the
  // JSON and with the paired difference of the grid average; with the sun as well there is
  // no daylight factor.
  const std::string text = box_with_opening(
      0.8, 0.5, true,
      "  - {type: grid, name: floor, corner: [0.5, 0.5, 0], u: [1, 0, 0], v: [0, 1, 0], nx: 3, "
      "ny: 3}\n");
  const SceneFile f = load_scene_text(text, "glazed_grid");
  const RunResult r = run(f, EstimatorKind::backward, 20000);
  EXPECT_NEAR(r.daylight_reference, kPi * 1000, 1e-6 * kPi * 1000);
  ASSERT_EQ(r.grids.size(), 1u);
  const GridResult& g = r.grids[0];
  ASSERT_TRUE(g.pol.has_df);
  ASSERT_TRUE(g.scalar.has_df);
  EXPECT_NEAR(g.pol.df_avg.mean, 100 * g.pol.avg.mean / (kPi * 1000), 1e-9);
  EXPECT_NEAR(g.pol.df_avg.err, 100 * g.pol.avg.err / (kPi * 1000), 1e-9);
  // The centre point is the brightest: the median is below it, the 5th percentile a corner.
  const double centre = 100 * r.detectors[1 + 4].pol.mean / (kPi * 1000);
  EXPECT_LT(g.pol.df_median.mean, centre);
  EXPECT_LE(g.pol.df_95.mean, g.pol.df_median.mean);
  EXPECT_GT(g.pol.df_95.mean, 0);
  // The paired dE_avg is the difference of the averages; an unpolarized sky through a pane
  // whose scalar twin is its M00 leaves it at round-off (the pane and walls are single
  // surfaces to unpolarized light).
  ASSERT_TRUE(g.has_diff);
  EXPECT_NEAR(g.diff.mean, g.pol.avg.mean - g.scalar.avg.mean, 1e-9 * g.pol.avg.mean);
  EXPECT_LT(std::fabs(g.diff.mean), 1e-9 * g.pol.avg.mean);
  const nlohmann::ordered_json j = results_to_json(f.scene, r, "glazed_grid");
  EXPECT_DOUBLE_EQ(j["grids"][0]["DF_avg_pol"].get<double>(), g.pol.df_avg.mean);
  EXPECT_DOUBLE_EQ(j["grids"][0]["DF_95_scalar"].get<double>(), g.scalar.df_95.mean);
  EXPECT_DOUBLE_EQ(j["outside_horizontal_illuminance"].get<double>(), r.daylight_reference);
  // With the sun too: no daylight factor.
  const SceneFile sunny =
      load_scene_text(replaced(text, "  - {type: sky, model: uniform, zenith_luminance: 1000}",
                               "  - {type: sky, model: uniform, zenith_luminance: 1000}\n"
                               "  - {type: sun, position: {azimuth: 0, altitude: 60}, "
                               "direct_normal_illuminance: 1000}"),
                      "sunny");
  const RunResult rs = run(sunny, EstimatorKind::backward, 1024);
  EXPECT_EQ(rs.daylight_reference, 0);
  EXPECT_FALSE(rs.grids[0].pol.has_df);
}

TEST(Daylight, APolarizedSkyAndTheSunThroughAPaneAgreeAcrossEstimators) {
  // The box's opening glazed, a clear sky (polarized) and the sun high in the south-east:
  // the forward paths from the sky's disc or through the pane (a portal), the local
  // estimate's and the walks' connections, and the walks leaving through the pane must all
  // count the same light. The local estimate alone misses what the pane reflects back into
  // the box (it cannot connect through a mirror: 3 % under the opening); `complete` adds
  // it, and its local part is what the local estimate counts (by near passes, within a
  // near field of a detector).
  std::string text = box_with_opening(1.2, 1.0, true,
                                      "  - {name: wall, position: [0, 1, 0.5], normal: [1, 0, 0]}\n"
                                      "  - {name: corner, position: [1.8, 1.8, 0], normal: [0, 0, "
                                      "1]}\n");
  text = replaced(text, "reflectance: 0}", "reflectance: 0.5}");
  text = replaced(text, "  - {type: sky, model: uniform, zenith_luminance: 1000}",
                  "  - {type: sky, model: cie_general, cie_type: 12, sun: {azimuth: 150, "
                  "altitude: 55}, zenith_luminance: 4000}\n"
                  "  - {type: sun, position: {azimuth: 150, altitude: 55}, "
                  "direct_normal_illuminance: 60000}");
  const SceneFile f = load_scene_text(text, "glazed");
  const RunResult local = run(f, EstimatorKind::local, 40000);
  const RunResult complete = run(f, EstimatorKind::complete, 40000);
  const RunResult backward = run(f, EstimatorKind::backward, 40000);
  expect_agreement(complete, backward, "complete and backward");
  ASSERT_TRUE(complete.has_local_part);
  for (std::size_t i = 0; i < local.detectors.size(); ++i) {
    const DetectorResult& d = complete.detectors[i];
    const Estimate& alone = local.detectors[i].pol;
    EXPECT_NEAR(alone.mean, d.local_pol.mean, 4 * std::hypot(alone.err, d.local_pol.err)) << i;
    EXPECT_LT(d.local_pol.mean, d.pol.mean) << i;  // the pane's reflection, which it misses
  }
  // The sky's polarization shows: dE is resolved at the detector under the opening.
  const Estimate& diff = backward.detectors[0].diff;
  EXPECT_GT(std::fabs(diff.mean), 4 * diff.err);
}

}  // namespace
}  // namespace stokeslux
