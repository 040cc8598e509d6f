#pragma once
// Runs histories of an estimator over all cores and turns them into per-detector means,
// standard errors and statistical checks.
//
// Reproducibility: history i always draws from the same stream (core/history_streams.h:
// Rng(seed, i), or its Sobol' point with RQMC), histories are grouped into
// fixed chunks whose sums are merged in chunk order (run/chunk_merger.h), so the numbers
// do not depend on the number of threads or MPI ranks. A run stops after `histories`, or, between
// rounds of chunks, once the target quantity's relative error is below `target_rel_error` at every
// target detector (deterministic too), or when `time_limit` has passed (the histories done then
// depend on the machine).
//
// Memory: a chunk's tallies go to a buffer from a pool of at most threads + 1 (or a few
// more where they are small); a finished chunk waits there until the chunks before it
// are merged, so memory is channels x bins times the pool, whatever the round's size.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/history_streams.h"
#include "results/checks.h"
#include "results/results.h"
#include "results/tally.h"
#include "run/run_state.h"
#include "run/team.h"
#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

struct Progress {
  std::uint64_t done = 0, total = 0;  // total: the most histories the run may take
  double elapsed = 0;                 // seconds
  double rel_error = 0;         // the largest relative error of the target quantity (inf: unscored)
  double target_rel_error = 0;  // 0: none
  double time_limit = 0;        // seconds, 0: none
  // With a target: the histories the errors so far predict it needs (error ~ 1 / sqrt(N));
  // 0 while a target detector is unscored.
  std::uint64_t predicted = 0;
  const char* unit = "histories";  // what `done` counts ("pixels" for a camera)
  std::string label;               // a camera's name; empty for the histories
  std::string stage;               // what the histories are for, shown first ("pilot of backward")
};

// Builds the estimator of a run; empty: the one `simulation.estimator` names (tests put
// their own here).
using EstimatorMaker =
    std::function<std::unique_ptr<Estimator>(const Scene&, const SimulationSettings&)>;

struct RunSettings {
  SimulationSettings simulation;
  int threads = 0;                                // 0: every core
  std::function<void(const Progress&)> progress;  // called between rounds of chunks
  EstimatorMaker estimator;
  // Set (by a signal handler: cli/interrupt.h) to stop at the next chunk: the histories
  // done so far make the results, stop_reason interrupted; cameras not finished by then
  // are left out.
  const std::atomic<bool>* interrupt = nullptr;
  // The MPI ranks sharing the run (run/team.h); null: this process alone. Every rank
  // calls run_simulation with the same scene and settings; the root's progress is shown,
  // and every rank returns the same results.
  Team* team = nullptr;
  // Called on the root with where the run stands: at the end of a round at least
  // `checkpoint_every` seconds after the last call, and when the run stops (however it
  // stops: the chunk boundary before a chunk the time limit cut short).
  std::function<void(const RunState&)> checkpoint;
  double checkpoint_every = 0;
  // A checkpoint's state of this scene and settings (the caller checked: checkpoint.h) to
  // go on from: the results are those of a run never stopped, where the stopping rules
  // are the same.
  const RunState* resume = nullptr;
};

// A run interrupted before its first chunk of histories was done: nothing to report.
struct RunInterrupted : std::runtime_error {
  RunInterrupted() : std::runtime_error("interrupted before any history was done") {}
};

// A history whose score is NaN or infinite: a bug, reported with what replays it.
struct NonFiniteScore : std::runtime_error {
  NonFiniteScore(std::uint64_t history, std::uint64_t seed);
  explicit NonFiniteScore(const std::string& what);  // a result, not one history
  std::uint64_t history = 0, seed = 0;
};

// The last guard before anything is printed or written: every estimate and error of the
// run (detectors, their parts and lights, grids, cameras, glare backgrounds) is finite;
// else NonFiniteScore naming the first that is not. A UGR is NaN only where it is not
// defined (no luminaire in view, no indirect light), which is reported as such.
void check_results_finite(const Scene& scene, const RunResult& r);

// The worker threads a run of `settings` uses on this rank: settings.threads, else the
// machine's cores shared by the ranks on it.
int run_threads(const RunSettings& settings, const Team& team);

// Throws NonFiniteScore, std::invalid_argument for a target detector the scene lacks, and
// ThreadsUnavailable (run/thread_start.h) where its threads cannot start.
RunResult run_simulation(const Scene& scene, const RunSettings& settings);

// The streams of a run's histories (its seed, and RQMC's randomizations).
inline HistoryStreams history_streams(const SimulationSettings& sim) {
  return {sim.seed, sim.randomizations};
}

// One history alone (index `history` of the run's seed): its scores per detector.
HistoryScores replay_history(const Scene& scene, const SimulationSettings& sim,
                             std::uint64_t history, PathCounters& counters,
                             const EstimatorMaker& estimator = {});

// A grid's metrics from its points' results and its per-history average; with the
// daylight factor's denominator `outside` (lx, 0: none) the daylight factors too.
GridMetrics grid_metrics(const DetectorGrid& g, const std::vector<DetectorResult>& points,
                         const Estimate& average, bool polarized, double outside = 0);

// Observer o's UGR from what it sees and its detector's result (its indirect part).
GlareResult rate_glare(const Scene& scene, const GlareObserver& o, const DetectorResult& eye);

LocalPart local_part(EstimatorKind k);

// Where trace_histories stopped: `end` is the first history not traced; `bad`: it scored
// a NaN or an infinity (its scores not added), else the count was done or the deadline
// passed.
struct TraceEnd {
  std::uint64_t end = 0;
  bool bad = false;
};
// Optional limits of trace_histories: a deadline, looked at every history, and a
// counter of the histories traced, for a progress line between merges.
struct TraceLimits {
  const std::chrono::steady_clock::time_point* deadline = nullptr;
  std::atomic<std::uint64_t>* traced = nullptr;
};

// Histories [first, first + count) on the calling thread, added to `tallies`.
TraceEnd trace_histories(const Estimator& estimator, const HistoryStreams& streams, LocalPart local,
                         std::uint64_t first, std::uint64_t count, HistoryScores& scratch,
                         TallyArray& tallies, PathCounters& counters,
                         const std::vector<DetectorGrid>& grids = {}, TraceLimits limits = {});

// The detectors a run's target applies to (simulation.target_detectors; all but the grid
// points left out when none are named); std::invalid_argument for a name the scene lacks.
std::vector<std::size_t> target_bins(const Scene& scene, const SimulationSettings& sim);

// The layout of a run's tallies, and their bins: the detectors, a grid average per grid,
// then the breakdown by light.
TallyLayout run_layout(const SimulationSettings& sim);
std::size_t run_bins(const Scene& scene);

}  // namespace stokeslux
