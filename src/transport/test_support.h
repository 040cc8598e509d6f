#pragma once
// Scenes built in code and histories traced straight through an estimator, for the
// transport layer's own tests: no scene files (io) and no runner (run). Histories use the
// runs' streams (core/history_streams.h) and tallies (results/tally.h), one thread.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "core/history_streams.h"
#include "results/results.h"
#include "results/tally.h"
#include "scene/scene.h"
#include "transport/estimator_factory.h"

namespace stokeslux::testing {

// The paper's room: a unit cube of one material facing inward, a Lambertian disc light of
// radius 0.05 and 1000 lm just below the ceiling's centre facing down, and the nine floor
// detectors P11..P33 at x, y in {0.25, 0.5, 0.75}. `wall` is the walls' material (index 0).
inline Scene paper_room_scene(const Material& wall) {
  Scene s;
  s.materials.push_back(wall);
  s.material_names.push_back("wall");
  add_box(s, {0, 0, 0}, {1, 1, 1}, 0, true);
  const Vec3 c{0.5, 0.5, 0.9999}, n{0, 0, -1};
  s.lights.push_back(Light::disc(c, n, 0.05, 1000));
  Primitive body = make_disc(c, n, 0.05, -1);
  body.light = 0;
  s.primitives.push_back(body);
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i)
      s.detectors.push_back({fmt::format("P{}{}", i, j), {0.25 * i, 0.25 * j, 0}, {0, 0, 1}});
  s.build();
  return s;
}

struct Traced {
  TallyArray tallies;
  std::uint64_t histories = 0;
  PathCounters counters;
  Estimate at(std::size_t bin, Channel c) const {
    return {tallies.mean(bin, c, histories), tallies.standard_error(bin, c, histories)};
  }
};

// The histories a statistical test traces when it asks for n. A sanitizer build runs 4-5
// times slower and is there to find memory errors and undefined behaviour, which do not need
// fine error bars: beyond 8192 it traces a quarter, at least 8192 (fewer would leave rare
// paths' errors badly estimated). The tests' tolerances are the runs' own standard errors,
// so they stay 4-sigma tests, only wider ones; a test that also demands a precision asks
// for its histories unscaled (run_unscaled).
inline std::uint64_t statistical_histories(std::uint64_t n) {
#ifdef STOKESLUX_SANITIZED_TESTS
  constexpr std::uint64_t kLeast = 8192;
  return n <= kLeast ? n : std::max(kLeast, n / 4);
#else
  return n;
#endif
}

// Traces histories 0 .. statistical_histories(n) - 1 of `seed` through estimator `kind`
// and tallies them; with `randomizations`, by randomized quasi-Monte Carlo.
inline Traced trace(const Scene& scene, EstimatorKind kind, const TransportOptions& options,
                    std::uint64_t n, std::uint64_t seed, int randomizations = 0) {
  n = statistical_histories(n);
  const LocalPart local = kind == EstimatorKind::local      ? LocalPart::whole
                          : kind == EstimatorKind::complete ? LocalPart::separate
                                                            : LocalPart::none;
  Traced t;
  TallyLayout layout = make_layout(options.polarized, options.scalar, local != LocalPart::none,
                                   local == LocalPart::separate, options.reweighted);
  layout.randomizations = randomizations;
  t.tallies = TallyArray(layout, scene.detectors.size());
  const HistoryStreams streams{seed, randomizations};
  const auto estimator = make_estimator(kind, scene, options);
  HistoryScores scores(scene.detectors.size());
  for (std::uint64_t i = 0; i < n; ++i) {
    Rng rng = streams(i);
    scores.clear();
    estimator->trace(rng, scores, t.counters);
    EXPECT_TRUE(add_history(scores, local, {}, t.tallies, streams.randomization(i)))
        << "history " << i;
  }
  t.histories = n;
  return t;
}

// The paper room's direct light: a Lambertian disc (radius R, luminance L) seen from a point on a
// parallel plane at distance h and horizontal offset d from its axis.
inline double disc_illuminance(double L, double R, double h, double d) {
  const double a = h * h + d * d;
  return std::numbers::pi * L / 2 *
         (1 - (a - R * R) / std::sqrt(std::pow(a + R * R, 2) - 4 * d * d * R * R));
}

// Integrates f(y) over a disc (centre c, unit normal n, radius r) with the midpoint rule
// in polar coordinates.
inline double integrate_disc(const Vec3& c, const Vec3& n, double r,
                             const std::function<double(const Vec3&)>& f) {
  constexpr double kPi = std::numbers::pi;
  Vec3 t, b;
  orthonormal_basis(n, t, b);
  const int nr = 300, nphi = 300;
  double sum = 0;
  for (int i = 0; i < nr; ++i) {
    const double rho = r * (i + 0.5) / nr;
    for (int j = 0; j < nphi; ++j) {
      const double phi = 2 * kPi * (j + 0.5) / nphi;
      sum += f(c + rho * (std::cos(phi) * t + std::sin(phi) * b)) * rho;
    }
  }
  return sum * (r / nr) * (2 * kPi / nphi);
}
}  // namespace stokeslux::testing
