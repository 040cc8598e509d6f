#pragma once
// The forward local estimate (docs/physics.md, eq. 17-20): the paper's method.

#include <vector>

#include "scene/scene.h"
#include "transport/detector_scoring.h"
#include "transport/estimator.h"
#include "transport/light_vertices.h"

namespace stokeslux {

class LocalEstimator : public Estimator {
 public:
  LocalEstimator(const Scene& scene, const TransportOptions& options);
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override {
    trace(rng, scores, counters, nullptr);
  }
  // The same, keeping every collision that scores (non-delta lobes) in `vertices` (cleared
  // first) when not null: the history's light vertices (transport/light_vertices.h).
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters,
             std::vector<LightVertex>* vertices) const;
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
  // Every detector visible from every surface point (an empty convex room): Lambertian
  // collisions score from the detectors' arrays, without shadow rays.
  bool always_visible_ = false;
  DetectorArrays arrays_;
  const double* near2() const { return near2_.empty() ? nullptr : near2_.data(); }
};

}  // namespace stokeslux
