#include "run/runner.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include "transport/estimator_factory.h"

namespace stokeslux {

namespace {

constexpr std::uint64_t kChunk = 1024;         // histories per chunk
constexpr std::uint64_t kChunksPerRound = 64;  // chunks between progress reports and checks
constexpr std::uint64_t kPilotChunks = 8;      // the first round: estimators balance from it

// The chunks of the next round. The first is a short pilot. Without a target, then fixed
// rounds (a progress report each). With one, each later round aims at the histories the
// errors so far predict (error ~ 1 / sqrt(n)) plus 10 %, at least 1/16 of those done (so
// the stopping rule is checked a bounded number of times) and at most as many as done
// (a wrong prediction costs at most a doubling, and progress keeps coming).
std::uint64_t next_round_chunks(std::uint64_t done_chunks, double rel_error, double target) {
  if (done_chunks == 0) return kPilotChunks;
  if (target <= 0) return kChunksPerRound;
  const double predicted =
      rel_error > 0 ? static_cast<double>(done_chunks) * (rel_error / target) * (rel_error / target)
                    : 0;
  const double wanted = 1.1 * (predicted - static_cast<double>(done_chunks));
  const std::uint64_t least = std::max<std::uint64_t>(1, done_chunks / 16);
  if (!(wanted > static_cast<double>(least))) return least;
  return std::min(done_chunks, static_cast<std::uint64_t>(std::ceil(wanted)));
}

Estimate estimate(const SampleSum& s, std::uint64_t n) {
  return {s.mean(n), s.standard_error(n)};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The largest relative error of the primary quantity (E_pol, or E_scalar without polarized
// transport) over the detectors. A detector that has scored nothing at all counts as
// converged: with no light reaching it there is nothing to wait for.
double max_relative_error(const std::vector<DetectorTally>& total, std::size_t n_det,
                          std::uint64_t n, bool polarized) {
  double worst = 0;
  for (std::size_t k = 0; k < n_det; ++k) {
    const SampleSum& s = polarized ? total[k].pol : total[k].scalar;
    const double mean = s.mean(n), err = s.standard_error(n);
    if (mean != 0) worst = std::max(worst, std::fabs(err / mean));
  }
  return worst;
}

}  // namespace

LocalPart local_part(EstimatorKind k) {
  switch (k) {
    case EstimatorKind::local:
      return LocalPart::whole;
    case EstimatorKind::complete:
      return LocalPart::separate;
    default:
      return LocalPart::none;
  }
}

void trace_histories(const Estimator& estimator, std::uint64_t seed, bool polarized,
                     LocalPart local, std::uint64_t first, std::uint64_t count,
                     HistoryScores& scratch, std::vector<DetectorTally>& tallies,
                     PathCounters& counters, const std::vector<DetectorGrid>& grids) {
  for (std::uint64_t i = first; i < first + count; ++i) {
    Rng rng(seed, i);
    scratch.clear();
    estimator.trace(rng, scratch, counters);
    add_history(scratch, tallies, polarized, local, grids);
  }
}

GridMetrics grid_metrics(const DetectorGrid& g, const std::vector<DetectorResult>& points,
                         const Estimate& average, bool polarized) {
  GridMetrics m;
  m.avg = average;
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny;
  for (std::size_t k = g.first; k < g.first + n; ++k) {
    const Estimate& e = polarized ? points[k].pol : points[k].scalar;
    if (k == g.first || e.mean < m.min.mean) m.min = e;
    if (k == g.first || e.mean > m.max.mean) m.max = e;
  }
  if (m.avg.mean > 0) {
    const double u0 = m.min.mean / m.avg.mean;
    const double rel_min = m.min.mean > 0 ? m.min.err / m.min.mean : 0;
    m.u0 = {u0, u0 * std::hypot(rel_min, m.avg.err / m.avg.mean)};
  }
  return m;
}

RunResult run_simulation(const Scene& scene, const RunSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const SimulationSettings& sim = settings.simulation;
  const std::unique_ptr<Estimator> estimator = make_estimator(sim.estimator, scene, sim.transport);
  const int threads = settings.threads > 0 ? settings.threads : omp_get_num_procs();
  const std::size_t n_det = scene.detectors.size();
  const std::size_t n_tally = n_det + scene.grids.size();  // grid averages after the points
  const LocalPart local = local_part(sim.estimator);
  const bool polarized = sim.transport.polarized;

  std::vector<DetectorTally> total(n_tally);
  PathCounters counters;
  std::vector<std::vector<DetectorTally>> chunk_tallies;
  std::vector<PathCounters> chunk_counters;
  std::vector<HistoryScores> scratch(threads, HistoryScores(n_det));

  const std::uint64_t max_n = sim.max_histories();
  const std::uint64_t n_chunks = (max_n + kChunk - 1) / kChunk;
  std::uint64_t done = 0;  // histories merged so far: always a prefix of 0, 1, 2, ...
  StopReason reason = StopReason::histories;
  double rel_error = 0;
  std::uint64_t round_size = 0;
  for (std::uint64_t round_start = 0; round_start < n_chunks; round_start += round_size) {
    round_size = next_round_chunks(round_start, rel_error, sim.target_rel_error);
    const auto in_round = static_cast<std::int64_t>(std::min(round_size, n_chunks - round_start));
    if (chunk_tallies.size() < static_cast<std::size_t>(in_round)) {
      chunk_tallies.resize(in_round, std::vector<DetectorTally>(n_tally));
      chunk_counters.resize(in_round);
    }
    // Threads take chunks in index order and finish every chunk they take, so whatever
    // the time limit stops, the chunks done form a prefix of the round.
    std::atomic<std::int64_t> next{0};
    std::atomic<bool> out_of_time{false};
#pragma omp parallel num_threads(threads)
    {
      HistoryScores& mine = scratch[omp_get_thread_num()];
      // Each thread sums into its own tallies and counters and hands them over per chunk:
      // neighbouring chunks' slots share cache lines, and counters change at every collision.
      std::vector<DetectorTally> tallies(n_tally);
      for (;;) {
        if (sim.time_limit > 0 && seconds_since(start) >= sim.time_limit) out_of_time = true;
        if (out_of_time) break;
        const std::int64_t c = next++;
        if (c >= in_round) break;
        std::fill(tallies.begin(), tallies.end(), DetectorTally{});
        PathCounters path_counters;
        const std::uint64_t first = (round_start + c) * kChunk;
        trace_histories(*estimator, sim.seed, polarized, local, first,
                        std::min(kChunk, max_n - first), mine, tallies, path_counters, scene.grids);
        chunk_tallies[c] = tallies;
        chunk_counters[c] = path_counters;
      }
    }
    const std::int64_t completed = std::min<std::int64_t>(next, in_round);
    // In chunk order, whatever thread computed each chunk.
    for (std::int64_t c = 0; c < completed; ++c) {
      for (std::size_t k = 0; k < n_tally; ++k)
        total[k].merge(chunk_tallies[c][k]);
      counters.merge(chunk_counters[c]);
    }
    done = std::min(max_n, (round_start + completed) * kChunk);
    rel_error = max_relative_error(total, n_det, done, polarized);
    if (settings.progress)
      settings.progress(
          {done, max_n, seconds_since(start), rel_error, sim.target_rel_error, sim.time_limit});
    if (out_of_time) {
      reason = StopReason::time_limit;
      break;
    }
    if (sim.target_rel_error > 0 && done > 0 && rel_error < sim.target_rel_error) {
      reason = StopReason::target_rel_error;
      break;
    }
    // Between rounds, while no thread traces: the estimator may rebalance its work from
    // the tallies so far (a deterministic function of them: reproducibility holds).
    if (round_start == 0) estimator->balance(total, done, counters);
  }

  RunResult r;
  r.histories = done;
  r.seconds = seconds_since(start);
  r.threads = threads;
  r.settings = sim;
  r.stop_reason = reason;
  r.counters = counters;
  r.specular_split = estimator->specular_split();
  r.has_local_part = local != LocalPart::none;
  for (std::size_t k = 0; k < n_det; ++k) {
    const DetectorTally& t = total[k];
    r.detectors.push_back({estimate(t.pol, done), estimate(t.scalar, done), estimate(t.diff, done),
                           estimate(t.direct, done), estimate(t.indirect, done),
                           estimate(t.local_pol, done), estimate(t.local_scalar, done),
                           estimate(t.missed, done), estimate(t.mirror, done),
                           estimate(t.angular, done)});
  }
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    const DetectorTally& t = total[n_det + g];
    r.grids.push_back({grid_metrics(scene.grids[g], r.detectors, estimate(t.pol, done), true),
                       grid_metrics(scene.grids[g], r.detectors, estimate(t.scalar, done), false)});
  }
  return r;
}

}  // namespace stokeslux
