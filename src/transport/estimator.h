#pragma once
// The interface every estimator implements: trace one history and score every detector.
// One virtual call per history (not per collision).

#include "core/rng.h"
#include "scene/results.h"
#include "scene/simulation.h"
#include "transport/history.h"

namespace stokeslux {

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Adds one history's scores to `scores` (cleared by the caller), drawing from `rng`, the
  // history's own stream.
  virtual void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const = 0;
};

}  // namespace stokeslux
