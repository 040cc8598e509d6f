#pragma once
// The backward (adjoint) estimator: for every detector, one path per history traced from
// the detector (cosine-weighted over its hemisphere) through diffuse and specular
// reflections, with next-event estimation and MIS (transport/backward_walk.h). Independent
// of the forward local estimate: agreement between the two is the check of both.

#include "scene/scene.h"
#include "transport/backward_walk.h"
#include "transport/estimator.h"

namespace stokeslux {

class BackwardEstimator : public Estimator {
 public:
  BackwardEstimator(const Scene& scene, const TransportOptions& options)
      : scene_(scene),
        options_(options),
        walker_(scene, options),
        exact_(exact_direct_light(scene, options)),
        stream_keys_(detector_stream_keys(scene.detectors)) {}
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;
  const ExactDirect* exact_part() const override { return exact_.any ? &exact_ : nullptr; }

 private:
  const Scene& scene_;
  TransportOptions options_;
  BackwardWalker walker_;
  ExactDirect exact_;  // the point-like lights' direct light, not scored per history
  std::vector<std::uint64_t> stream_keys_;  // each detector's walks draw from their own stream
};

}  // namespace stokeslux
