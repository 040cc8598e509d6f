// Analog simulation (estimator direct) against the local estimate and the disc formula.

#include "transport/direct.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenarios/test_scenes.h"

namespace stokeslux {
namespace {

using testing::paper_room;
using testing::run;
constexpr double kPi = std::numbers::pi;

// The paper room: its disc seen at horizontal offset d on the floor.
double disc_illuminance(double d) {
  return testing::disc_illuminance(1000 / (kPi * kPi * 0.05 * 0.05), 0.05, 0.9999, d);
}

// The direct illuminance averaged over a receiving disc of radius r around floor point p:
// what analog simulation estimates instead of the point value.
double disc_averaged(const Vec3& p, double r) {
  return testing::integrate_disc(
             p, {0, 0, 1}, r,
             [](const Vec3& q) { return disc_illuminance(std::hypot(q.x - 0.5, q.y - 0.5)); }) /
         (kPi * r * r);
}

std::vector<Override> with_radius(double r, std::vector<Override> o) {
  for (int i = 0; i < 9; ++i)
    o.push_back({"detectors." + std::to_string(i) + ".radius", std::to_string(r)});
  return o;
}

TEST(Direct, FirstFlightsMatchTheDiscAveragedDirectIlluminance) {
  // A large receiving disc makes the bias (about -1 %) larger than the error bars.
  const SceneFile f = paper_room(with_radius(0.1, {{"materials.wall.specular_fraction", "0"}}));
  const RunResult r = testing::run_unscaled(f, EstimatorKind::direct, 1000000);
  int biased = 0;
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    const Vec3 p = f.scene.detectors[i].position;
    const double point = disc_illuminance(std::hypot(p.x - 0.5, p.y - 0.5));
    const double averaged = disc_averaged(p, 0.1);
    const Estimate& e = r.detectors[i].direct;
    EXPECT_NEAR(e.mean, averaged, 4 * e.err) << f.scene.detectors[i].name;
    EXPECT_NEAR(e.mean, averaged, 0.03 * averaged) << f.scene.detectors[i].name;
    biased += std::fabs(e.mean - point) > std::fabs(e.mean - averaged);
  }
  EXPECT_GE(biased, 6);  // the disc average is the better description at most points
}

TEST(Direct, AgreesWithTheLocalEstimateOnceTheDiscBiasIsAccountedFor) {
  const SceneFile f = paper_room(with_radius(0.1, {{"materials.wall.specular_fraction", "0"}}));
  const RunResult direct = run(f, EstimatorKind::direct, 1000000);
  const RunResult local = run(f, EstimatorKind::local, 200000);
  for (std::size_t i = 0; i < direct.detectors.size(); ++i) {
    const Vec3 p = f.scene.detectors[i].position;
    // The direct part's bias is known exactly; the reflected light varies slowly across the
    // disc (its curvature bias is far below the error bars here).
    const double bias = disc_averaged(p, 0.1) - disc_illuminance(std::hypot(p.x - 0.5, p.y - 0.5));
    const Estimate& d = direct.detectors[i].pol;
    const Estimate& l = local.detectors[i].pol;
    EXPECT_NEAR(d.mean, l.mean + bias, 4 * std::hypot(d.err, l.err)) << f.scene.detectors[i].name;
    EXPECT_EQ(direct.detectors[i].pol.mean, direct.detectors[i].scalar.mean);  // a = 0
  }
}

TEST(Direct, SeesSpecularPathsThatTheLocalEstimateMisses) {
  const SceneFile f = paper_room(with_radius(0.1, {{"materials.wall.specular_fraction", "1"}}));
  const RunResult direct = run(f, EstimatorKind::direct, 1000000);
  const RunResult complete = run(f, EstimatorKind::complete, 100000);
  for (std::size_t i = 0; i < direct.detectors.size(); ++i) {
    const Estimate& d = direct.detectors[i].indirect;
    const Estimate& c = complete.detectors[i].indirect;
    EXPECT_GT(d.mean, 5 * d.err);
    EXPECT_NEAR(d.mean, c.mean, 4 * std::hypot(d.err, c.err) + 0.02 * c.mean);
  }
}

}  // namespace
}  // namespace stokeslux
