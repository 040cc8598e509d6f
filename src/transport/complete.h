#pragma once
// The complete estimate: the forward local estimate (the paper's method) plus the paths it
// cannot see, those whose last reflection before the detector is specular.
//
// The split, so that every light path is counted exactly once: a path reaches the
// detector either straight from a light (local estimate, n = 0), or from a last vertex x
// whose reflection towards the detector is diffuse (local estimate: the diffuse kernel at
// x), or from a last vertex whose reflection towards the detector is the delta lobe. Only
// the last kind is missing. For it, per history and detector, a backward walk starts at
// the detector (cosine-weighted direction), and at its first hit starts one walk per delta
// lobe (reflection and refraction), each with weight w_k M_k (the lobe's share times its
// Mueller matrix: forced, not sampled), continued as a full backward walk (any lobes,
// next-event estimation at non-delta vertices, MIS). Thin sheets (null lobes) on the way
// are passed with their matrices, as the local estimate's shadow rays pass them. A walk
// whose first hit is a light or a surface without a delta lobe adds nothing: those paths
// belong to the local estimate.

#include "scene/scene.h"
#include "transport/backward_walk.h"
#include "transport/estimator.h"
#include "transport/local_estimate.h"

namespace stokeslux {

class CompleteEstimator : public Estimator {
 public:
  CompleteEstimator(const Scene& scene, const TransportOptions& options)
      : scene_(scene), options_(options), local_(scene, options), walker_(scene, options) {}
  // scores.local_* receive the local-estimate part alone.
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;

 private:
  const Scene& scene_;
  TransportOptions options_;
  LocalEstimator local_;
  BackwardWalker walker_;
};

}  // namespace stokeslux
