#pragma once
// The forward local estimate (docs/physics.md, eq. 17-20): the paper's method.

#include <vector>

#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

class LocalEstimator : public Estimator {
 public:
  LocalEstimator(const Scene& scene, const TransportOptions& options);
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;
  const ExactDirect* exact_part() const override { return exact_.any ? &exact_ : nullptr; }
  // Per detector, the radius of a near field whose collisions this estimate leaves out
  // (the complete estimator's near passes count their light instead); 0: none.
  void leave_out_near_fields(const std::vector<double>& radius);

 private:
  // The lights at infinity's direct light at every detector: per detector and light, a
  // direction drawn from the light and a shadow ray (a light at infinity has no point
  // that could score the detectors as an area light's emission point does).
  void score_direct_from_infinity(Rng& rng, HistoryScores& scores, PathCounters& counters) const;

  const Scene& scene_;
  TransportOptions options_;
  ExactDirect exact_;                 // the point-like lights' direct light, not scored per history
  std::vector<int> light_primitive_;  // the body primitive of each light, -1 if none
  std::vector<double> near2_;         // the near fields' squared radii (empty: none)
  const double* near2() const { return near2_.empty() ? nullptr : near2_.data(); }
};

}  // namespace stokeslux
