#pragma once
// The forward local estimate (MODEL.md section 5, eq. 17-20): the paper's method.

#include <vector>

#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

class LocalEstimator : public Estimator {
 public:
  LocalEstimator(const Scene& scene, const TransportOptions& options);
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;

 private:
  const Scene& scene_;
  TransportOptions options_;
  std::vector<int> light_primitive_;  // the body primitive of each light, -1 if none
};

}  // namespace stokeslux
