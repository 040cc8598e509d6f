#pragma once
// Analog ("direct") simulation, the paper's baseline: photons traced from the lights exactly
// as in the local estimate, but a detector counts only the photons that actually cross a
// small receiving disc around it (radius PointDetector::radius, in the detector's plane,
// from the side its normal faces): E = flux received / disc area. The disc is virtual (it
// blocks nothing). The estimate is of the illuminance averaged over the disc, which is
// biased against the point value by about (r^2 / 8) times the Laplacian of E.

#include <vector>

#include "scene/scene.h"
#include "transport/estimator.h"

namespace stokeslux {

class DirectEstimator : public Estimator {
 public:
  DirectEstimator(const Scene& scene, const TransportOptions& options);
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;

 private:
  const Scene& scene_;
  TransportOptions options_;
  std::vector<int> light_primitive_;
};

}  // namespace stokeslux
