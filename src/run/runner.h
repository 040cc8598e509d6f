#pragma once
// Runs histories of an estimator over all cores and turns them into per-detector means
// and standard errors.
//
// Reproducibility: history i always draws from Rng(seed, i), histories are grouped into
// fixed chunks whose sums are merged in chunk order, so the numbers do not depend on the
// number of threads. A run stops after `histories`, or, between rounds of chunks, once every
// detector's relative error is below `target_rel_error` (deterministic too), or when
// `time_limit` has passed (the histories done then depend on the machine).

#include <cstdint>
#include <functional>
#include <vector>

#include "scene/results.h"
#include "scene/scene.h"
#include "transport/estimator.h"
#include "transport/tally.h"

namespace stokeslux {

struct Progress {
  std::uint64_t done = 0, total = 0;  // total: the most histories the run may take
  double elapsed = 0;                 // seconds
  double rel_error = 0;               // the largest relative error of E_pol over the detectors
  double target_rel_error = 0;        // 0: none
  double time_limit = 0;              // seconds, 0: none
};

struct RunSettings {
  SimulationSettings simulation;
  int threads = 0;                                // 0: every core
  std::function<void(const Progress&)> progress;  // called between rounds of chunks
};

RunResult run_simulation(const Scene& scene, const RunSettings& settings);

// A grid's metrics from its points' results and its per-history average.
GridMetrics grid_metrics(const DetectorGrid& g, const std::vector<DetectorResult>& points,
                         const Estimate& average, bool polarized);

// Histories [first, first + count) on the calling thread, added to `tallies`.
LocalPart local_part(EstimatorKind k);
void trace_histories(const Estimator& estimator, std::uint64_t seed, bool polarized,
                     LocalPart local, std::uint64_t first, std::uint64_t count,
                     HistoryScores& scratch, std::vector<DetectorTally>& tallies,
                     PathCounters& counters, const std::vector<DetectorGrid>& grids = {});

}  // namespace stokeslux
