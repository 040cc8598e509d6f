#include "run/runner.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "transport/estimator_factory.h"

namespace stokeslux {

namespace {

constexpr std::uint64_t kChunk = 1024;         // histories per chunk
constexpr std::uint64_t kChunksPerRound = 64;  // chunks between progress reports

Estimate estimate(const SampleSum& s, std::uint64_t n) {
  return {s.mean(n), s.standard_error(n)};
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
                     PathCounters& counters) {
  for (std::uint64_t i = first; i < first + count; ++i) {
    Rng rng(seed, i);
    scratch.clear();
    estimator.trace(rng, scratch, counters);
    add_history(scratch, tallies, polarized, local);
  }
}

RunResult run_simulation(const Scene& scene, const RunSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const SimulationSettings& sim = settings.simulation;
  const std::unique_ptr<Estimator> estimator = make_estimator(sim.estimator, scene, sim.transport);
  const int threads = settings.threads > 0 ? settings.threads : omp_get_num_procs();
  const std::size_t n_det = scene.detectors.size();
  const LocalPart local = local_part(sim.estimator);

  std::vector<DetectorTally> total(n_det);
  PathCounters counters;
  std::vector<std::vector<DetectorTally>> chunk_tallies(kChunksPerRound,
                                                        std::vector<DetectorTally>(n_det));
  std::vector<PathCounters> chunk_counters(kChunksPerRound);
  std::vector<HistoryScores> scratch(threads, HistoryScores(n_det));

  const std::uint64_t n = sim.histories;
  const std::uint64_t n_chunks = (n + kChunk - 1) / kChunk;
  for (std::uint64_t round_start = 0; round_start < n_chunks; round_start += kChunksPerRound) {
    const auto in_round =
        static_cast<std::int64_t>(std::min(kChunksPerRound, n_chunks - round_start));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::int64_t c = 0; c < in_round; ++c) {
      std::fill(chunk_tallies[c].begin(), chunk_tallies[c].end(), DetectorTally{});
      chunk_counters[c] = {};
      const std::uint64_t first = (round_start + c) * kChunk;
      trace_histories(*estimator, sim.seed, sim.transport.polarized, local, first,
                      std::min(kChunk, n - first), scratch[omp_get_thread_num()], chunk_tallies[c],
                      chunk_counters[c]);
    }
    // In chunk order, whatever thread computed each chunk.
    for (std::int64_t c = 0; c < in_round; ++c) {
      for (std::size_t k = 0; k < n_det; ++k)
        total[k].merge(chunk_tallies[c][k]);
      counters.merge(chunk_counters[c]);
    }
    if (settings.progress) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      settings.progress({std::min(n, (round_start + in_round) * kChunk), n, elapsed});
    }
  }

  RunResult r;
  r.histories = n;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.threads = threads;
  r.settings = sim;
  r.counters = counters;
  r.has_local_part = local != LocalPart::none;
  for (const DetectorTally& t : total)
    r.detectors.push_back({estimate(t.pol, n), estimate(t.scalar, n), estimate(t.diff, n),
                           estimate(t.direct, n), estimate(t.indirect, n), estimate(t.local_pol, n),
                           estimate(t.local_scalar, n), estimate(t.missed, n)});
  return r;
}

}  // namespace stokeslux
