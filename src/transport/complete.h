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
//
// Near fields: within radius R_k of detector k (near_field_radii) a collision does not
// score k in the local estimate; a near pass per history walks from the detector instead
// and, where its first surface (past thin sheets) lies within R_k, counts that vertex's
// non-delta light (next-event estimation, and a walk on from a non-delta direction). A
// path's last vertex lies inside or outside, so it is counted once; the pass's light is
// the local part's. It removes the local estimate's 1 / r^2 noise near walls.
//
// Balance: the specular part costs far more per history than the local part where walls
// are glossy (a walk per detector and lobe), while its variance is often the smaller. Per
// detector k it is made split_k times per history (a fraction: with that probability),
// each pass scoring 1 / split_k of its result, so every history stays unbiased. With
// specular_split 0 (auto) split_k minimises the variance per unit of work,
// split_k = sqrt((V_S / c_S) / (V_L / c_L)) (V: per-history variances of the specular and
// local parts at detector k, c: their work in rays cast), from the pilot round.

#include <vector>

#include "scene/scene.h"
#include "transport/backward_walk.h"
#include "transport/estimator.h"
#include "transport/local_estimate.h"

namespace stokeslux {

// The near fields' radii per detector for simulation.near_field (`setting`: > 0 that
// radius for every detector, 0 none, < 0 auto: kNearFieldShare of the upper quartile of
// the distances to the surfaces the detector sees, where some surface with a non-delta lobe
// is nearer than that; 0 where none is).
constexpr double kNearFieldShare = 0.4;
std::vector<double> near_field_radii(const Scene& scene, double setting);

class CompleteEstimator : public Estimator {
 public:
  CompleteEstimator(const Scene& scene, const TransportOptions& options);
  // scores.local_* receive the local-estimate part alone.
  void trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const override;
  void balance(const TallyArray& tallies, std::uint64_t n, const PathCounters& counters) override;
  std::vector<double> balance_state() const override { return split_; }
  void restore_balance(const std::vector<double>& state) override;
  std::vector<double> specular_split() const override {
    return specular_part_ ? split_ : std::vector<double>{};
  }
  // The local part's: the point-like lights' direct light.
  const ExactDirect* exact_part() const override { return local_.exact_part(); }

 private:
  // The forced walks of one pass for detector k, added to scores with factor `weight`.
  void specular_pass(std::size_t k, double weight, Rng& rng, HistoryScores& scores,
                     PathCounters& counters) const;
  // The near pass of detector k: light whose last diffuse reflection lies within the
  // detector's near field, by a backward walk, added to scores (and its local part).
  void near_pass(std::size_t k, Rng& rng, HistoryScores& scores, PathCounters& counters) const;

  const Scene& scene_;
  TransportOptions options_;
  LocalEstimator local_;
  BackwardWalker walker_;
  std::vector<double> split_;               // passes per history, per detector
  std::vector<double> near_radius_;         // per detector, its near field's (0: none)
  std::vector<std::uint64_t> stream_keys_;  // each detector's walks draw from their own stream
  bool specular_part_;                      // some material has a delta or null lobe
  // The point-like lights seen at each detector through mirror images: no random number
  // is drawn for them, so they are a constant of the run.
  std::vector<WalkScore> point_images_;
  // Their breakdown by light: [detector][light] (empty with one light).
  std::vector<std::vector<double>> point_images_by_light_;
};

}  // namespace stokeslux
