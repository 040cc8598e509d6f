#pragma once
// The interface every estimator implements: trace one history and score every detector.
// One virtual call per history (not per collision).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/rng.h"
#include "results/history.h"
#include "results/results.h"
#include "results/simulation.h"
#include "results/tally.h"
#include "transport/exact_direct.h"

namespace stokeslux {

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Adds one history's scores to `scores` (cleared by the caller), drawing from `rng`, the
  // history's own stream.
  virtual void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const = 0;
  // Called once, after the pilot round and while no thread traces, with the tallies and
  // counters of the first n histories: an estimator may rebalance its work from them (a
  // deterministic function of them, so runs stay reproducible). Every history stays
  // unbiased whatever it chooses, and the histories stay independent, so the errors hold.
  virtual void balance(const TallyArray& tallies, std::uint64_t n, const PathCounters& counters) {
    (void)tallies, (void)n, (void)counters;
  }
  // What balance() decided, for a checkpoint or another MPI rank, and its restoring (the
  // same numbers: the histories after it trace as they would have). restore_balance
  // throws std::invalid_argument for numbers that cannot be this estimator's.
  virtual std::vector<double> balance_state() const { return {}; }
  virtual void restore_balance(const std::vector<double>& state) {
    if (!state.empty()) throw std::invalid_argument("this estimator keeps no balance");
  }
  // complete: the specular-part passes per history and detector; empty for the others.
  virtual std::vector<double> specular_split() const { return {}; }
  // What the estimator computes exactly and leaves out of its histories (the point-like
  // lights' direct light, transport/exact_direct.h): the run adds it to every mean. Null
  // where it leaves nothing out.
  virtual const ExactDirect* exact_part() const { return nullptr; }
};

}  // namespace stokeslux
