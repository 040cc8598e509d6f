// The statistical checks (run/checks.h) and what the stopping rule and the run do with
// tallies that cannot be trusted: detectors close to lit surfaces, detectors nothing
// reaches, non-finite scores.
#include "results/checks.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fmt/format.h>
#include <cmath>
#include <limits>
#include <string>

#include "io/scene_file.h"
#include "run/runner.h"
#include "scenarios/test_scenes.h"
#include "transport/estimator_factory.h"

namespace stokeslux {
namespace {

// The paper's room (a = 0.6), with the detectors the checks must flag added after its nine.
const std::string kRoom = [] {
  std::string text = testing::kPaperRoom;
  text.replace(text.find("simulation:"), std::string::npos,
               R"(  - {name: wall_1mm, position: [0.999, 0.5, 0.5], normal: [1, 0, 0]}
  - {name: corner, position: [0.01, 0.01, 0], normal: [0, 0, 1]}
simulation: {seed: 3, estimator: local}
)");
  return text;
}();

RunResult run(const SceneFile& f, std::uint64_t histories, const EstimatorMaker& maker = {}) {
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.histories = histories;
  s.simulation.histories_given = true;
  s.threads = 2;
  s.estimator = maker;
  return run_simulation(f.scene, s);
}

TEST(Checks, FlagDetectorsNearLitSurfacesAndPassThePaperRoom) {
  const SceneFile f = load_scene_text(kRoom, "room");
  const RunResult r = run(f, 200000);
  for (int i = 0; i < 9; ++i) {
    const TallyChecks& c = r.detectors[i].checks;
    EXPECT_TRUE(c.passed) << f.scene.detectors[i].name << " R " << c.R << " VOV " << c.vov
                          << " tail " << c.tail_slope << " decline " << c.r_decline << " FOM "
                          << c.fom_trend;
    EXPECT_TRUE(c.trends_judged());
    EXPECT_GE(c.tail_points, 90);
    EXPECT_NEAR(c.r_decline, -0.5, 0.1);
  }
  // A millimetre from a lit wall, and a centimetre from a corner's two walls: a collision
  // next to the detector scores up to 10^6 times the average; the score's tail is too
  // heavy for a trustworthy error, however small R looks.
  for (int i : {9, 10}) {
    const TallyChecks& c = r.detectors[i].checks;
    EXPECT_TRUE(c.scored);
    EXPECT_FALSE(c.passed) << f.scene.detectors[i].name;
    EXPECT_FALSE(c.tail_ok) << f.scene.detectors[i].name << " tail " << c.tail_slope;
    EXPECT_LT(c.tail_slope, 2.5);
  }
  EXPECT_FALSE(r.detectors[9].checks.vov_ok);
}

TEST(Checks, VarianceOfTheVarianceMatchesItsDefinition) {
  // Scores 0 and 1 with probability 1/2 (a light that hits one of two detectors): VOV =
  // sum (x - m)^4 / (sum (x - m)^2)^2 - 1/N = 1/N - 1/N = 0 for a symmetric two-point law,
  // and for 1 with probability p: (1 - 3p + 3p^2) / (N p (1 - p)) - 1 / N.
  const TallyLayout layout = make_layout(true, true, false, false, false);
  TallyArray t(layout, 1);
  const std::uint64_t n = 10000;
  std::uint64_t ones = 0;
  Rng rng(1, 2);
  std::vector<double> v(layout.size(), 0.0);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double x = rng.uniform() < 0.1 ? 1.0 : 0.0;
    ones += x > 0;
    v[layout.column(Channel::pol)] = x;
    t.add(0, v.data());
  }
  const double p = static_cast<double>(ones) / n, dn = static_cast<double>(n);
  const TallyChecks c = check_tally(t, 0, n, 1.0, 1.0, ErrorHistory(1));
  EXPECT_NEAR(c.vov, (1 - 3 * p + 3 * p * p) / (dn * p * (1 - p)) - 1 / dn, 1e-9);
  EXPECT_NEAR(c.R, std::sqrt((1 - p) / (p * (dn - 1))), 1e-9);
  // Bounded scores: no tail, slope capped (judged from 50,000 histories on).
  EXPECT_EQ(c.tail_points, 0);
  EXPECT_TRUE(c.tail_ok);
}

TEST(Checks, TailSlopeOfParetoScoresIsFound) {
  // Scores with density ~ x^-(a + 1) above 1: MCNP's slope is a + 1.
  for (double a : {1.5, 3.0}) {
    const TallyLayout layout = make_layout(true, true, false, false, false);
    TallyArray t(layout, 1);
    Rng rng(7, 0);
    std::vector<double> v(layout.size(), 0.0);
    const std::uint64_t n = 200000;
    for (std::uint64_t i = 0; i < n; ++i) {
      v[layout.column(Channel::pol)] = std::pow(1 - rng.uniform(), -1 / a);
      t.add(0, v.data());
    }
    const TallyChecks c = check_tally(t, 0, n, 1.0, 1.0, ErrorHistory(1));
    // Hill's estimate over 99 points: about 10 % relative error.
    EXPECT_NEAR(c.tail_slope, a + 1, 0.4 * a) << a;
    EXPECT_EQ(c.tail_ok, a + 1 >= 3) << a;
  }
}

TEST(Checks, DifferencesAreCheckedOnTheirOwn) {
  // E bounded and well behaved; dE = E_pol - E_scalar, in turn with a heavy tail of either
  // sign (|dE| with density ~ x^-2.5: slope 2.5), bounded around zero (its R is huge, which
  // is no failure for a difference), and zero in every history.
  const TallyLayout layout = make_layout(true, true, false, false, false);
  ASSERT_TRUE(layout.paired);
  for (int kind = 0; kind < 3; ++kind) {
    TallyArray t(layout, 1);
    Rng rng(9, kind);
    std::vector<double> v(layout.size(), 0.0);
    const std::uint64_t n = 200000;
    for (std::uint64_t i = 0; i < n; ++i) {
      const double sign = rng.uniform() < 0.5 ? -1 : 1;
      const double d = kind == 0   ? sign * std::pow(1 - rng.uniform(), -1 / 1.5)
                       : kind == 1 ? 0.01 * (rng.uniform() - 0.5)
                                   : 0.0;
      v[layout.column(Channel::scalar)] = 10 + rng.uniform();
      v[layout.column(Channel::pol)] = v[layout.column(Channel::scalar)] + d;
      v[layout.column(Channel::diff)] = d;
      t.add(0, v.data());
    }
    ErrorHistory h(1, true);
    const TallyChecks e = check_tally(t, 0, n, 1.0, 1.0, h);
    const TallyChecks c = check_tally(t, 0, n, 1.0, 1.0, h, Checked::dE);
    if (kind != 0) {
      EXPECT_TRUE(e.passed) << kind;
    }
    if (kind == 0) {
      EXPECT_NEAR(c.tail_slope, 2.5, 0.6);
      EXPECT_FALSE(c.tail_ok);
      EXPECT_FALSE(c.passed);
    } else if (kind == 1) {
      EXPECT_FALSE(c.r_ok);  // R of a mean near zero
      EXPECT_TRUE(c.tail_ok && c.vov_ok);
      EXPECT_TRUE(c.passed);
    } else {
      EXPECT_FALSE(c.scored);
      EXPECT_TRUE(c.passed);
    }
  }
  // Without both transports dE is not checked: no largest scores are kept for it.
  TallyArray single(make_layout(true, false, false, false, false), 1);
  EXPECT_TRUE(single.largest(0, Checked::dE).empty());
}

TEST(Checks, ADetectorNothingReachesNeverMeetsTheTarget) {
  // A detector outside the closed room: every shadow ray to it is blocked.
  SceneFile f = load_scene_text(kRoom, "room",
                                {{"detectors.9.position", "[1.5, 0.5, 0.5]"},
                                 {"detectors.10.position", "[0.1, 0.1, 0]"},
                                 {"simulation.target_rel_error", "0.01"}});
  RunSettings s;
  s.simulation = f.settings;
  s.threads = 2;
  std::vector<Progress> seen;
  s.progress = [&](const Progress& p) { seen.push_back(p); };
  const RunResult r = run_simulation(f.scene, s);
  EXPECT_EQ(r.stop_reason, StopReason::unscored);
  EXPECT_FALSE(r.detectors[9].checks.scored);
  EXPECT_FALSE(r.detectors[9].checks.passed);
  // Every other detector met the target long before the run gave up.
  for (int i = 0; i < 9; ++i)
    EXPECT_LT(r.detectors[i].pol.err, 0.01 * r.detectors[i].pol.mean);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::isinf(seen.back().rel_error));
  EXPECT_EQ(seen.back().predicted, 0u);
  // Without it the same run stops on the target, and says how far it had to go.
  f.settings.target_detectors = {"P11", "P22"};
  f.settings.target_rel_error = 0.0005;
  s.simulation = f.settings;
  seen.clear();
  const RunResult t = run_simulation(f.scene, s);
  EXPECT_EQ(t.stop_reason, StopReason::target_rel_error);
  EXPECT_GT(seen.front().predicted, seen.front().done);
  EXPECT_NEAR(static_cast<double>(seen.front().predicted), static_cast<double>(t.histories),
              0.5 * static_cast<double>(t.histories));
}

TEST(Checks, TargetQuantityAndDetectorsAreReadAndChecked) {
  const SceneFile f = load_scene_text(kRoom, "room",
                                      {{"simulation.target_rel_error", "0.05"},
                                       {"simulation.target_quantity", "dE"},
                                       {"simulation.target_detectors", "[P22]"}});
  EXPECT_EQ(f.settings.target_quantity, TargetQuantity::diff);
  ASSERT_EQ(f.settings.target_detectors.size(), 1u);
  RunSettings s;
  s.simulation = f.settings;
  s.threads = 2;
  const RunResult r = run_simulation(f.scene, s);
  EXPECT_EQ(r.stop_reason, StopReason::target_rel_error);
  EXPECT_LT(r.detectors[4].diff.err, 0.05 * std::fabs(r.detectors[4].diff.mean));
  EXPECT_THROW(load_scene_text(kRoom, "room", {{"simulation.target_detectors", "[P99]"}}),
               InputError);
  EXPECT_THROW(
      load_scene_text(kRoom, "room",
                      {{"simulation.polarization", "on"}, {"simulation.target_quantity", "dE"}}),
      InputError);
}

// An estimator that scores a NaN at one history (found by its random stream), as a bug in
// a material would.
class NanAt : public Estimator {
 public:
  NanAt(std::unique_ptr<Estimator> inner, std::uint64_t seed, std::uint64_t history)
      : inner_(std::move(inner)), probe_(Rng(seed, history).next_u64()) {}
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override {
    Rng copy = rng;
    const bool bad = copy.next_u64() == probe_;
    inner_->trace(rng, scores, counters);
    if (bad) scores.scalar[0] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  std::unique_ptr<Estimator> inner_;
  std::uint64_t probe_;
};

TEST(Checks, ANonFiniteScoreStopsTheRunAtItsHistoryAndReplays) {
  const SceneFile f = load_scene_text(kRoom, "room");
  const std::uint64_t bad = 5000 + 37;  // in the fifth chunk
  const EstimatorMaker maker = [&](const Scene& scene, const SimulationSettings& sim) {
    return std::make_unique<NanAt>(make_estimator(sim.estimator, scene, sim.transport), sim.seed,
                                   bad);
  };
  try {
    run(f, 20000, maker);
    ADD_FAILURE() << "the run did not stop";
  } catch (const NonFiniteScore& e) {
    EXPECT_EQ(e.history, bad);
    EXPECT_EQ(e.seed, f.settings.seed);
    EXPECT_NE(std::string(e.what()).find("--replay-history 5037"), std::string::npos);
  }
  PathCounters counters;
  EXPECT_TRUE(std::isnan(replay_history(f.scene, f.settings, bad, counters, maker).scalar[0]));
  EXPECT_TRUE(
      std::isfinite(replay_history(f.scene, f.settings, bad - 1, counters, maker).scalar[0]));
  EXPECT_GT(counters.collisions, 0u);
}

// The last guard: any result that is not finite stops the run with its name, whatever
// produced it (a sum overflowing, a derived quantity); an undefined UGR (NaN) does not.
TEST(Checks, ANonFiniteResultIsNeverReported) {
  const SceneFile f = load_scene_text(kRoom, "room");
  RunResult r = run(f, 2000);
  EXPECT_NO_THROW(check_results_finite(f.scene, r));
  r.glare.push_back({"eye", 0, {std::nan(""), 0}, {1, 0.1}, {}});
  EXPECT_NO_THROW(check_results_finite(f.scene, r));
  const auto expect_refused = [&](RunResult bad, const std::string& what) {
    try {
      check_results_finite(f.scene, bad);
      ADD_FAILURE() << what << " passed";
    } catch (const NonFiniteScore& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  RunResult a = r;
  a.detectors[3].diff.err = std::numeric_limits<double>::infinity();
  expect_refused(a, "detector P12's dE");
  RunResult b = r;
  b.glare.back().background.mean = std::nan("");
  expect_refused(b, "observer eye's background luminance");
  RunResult c = r;
  c.detectors[0].reweighted_diff.mean = -std::numeric_limits<double>::infinity();
  expect_refused(c, "detector P11's dE_angular");
}

// Peak memory of a run with a grid of a million points: channels x bins per buffer, a
// bounded pool of buffers.
TEST(Checks, AMillionPointGridRunsInLessThanTwoGigabytes) {
  const SceneFile f = load_scene_text(R"(
surfaces: []
lights: [{type: point, position: [0.5, 0.5, 1], flux: 1000}]
detectors: [{type: grid, name: big, corner: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], nx: 1000, ny: 1000}]
simulation: {seed: 1, estimator: local}
)",
                                      "big");
  ASSERT_EQ(f.scene.detectors.size(), 1000000u);
  const RunResult r = run(f, 4);
  EXPECT_GT(r.grids[0].pol.avg.mean, 0);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const double gib = static_cast<double>(u.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss: KiB
  RecordProperty("peak_rss_gib", fmt::format("{:.3f}", gib));
  EXPECT_LT(gib, 2.0);
}

}  // namespace
}  // namespace stokeslux
