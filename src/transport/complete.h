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
// Shared light paths: in a scene without delta or null lobes, the vertex y the pass found
// takes its indirect light from the history's own forward paths instead of a walk on: every
// collision z of theirs at least kSharedNearShare R_k from y sends y its light (the local
// estimate's kernel from z to y, a shadow ray), and light whose last vertex before y lies
// nearer than that is found by one direction drawn at y (next-event estimation and a walk
// on from its hit, as before). Next-event estimation at y then has no partner (weight 1).
// A walk on costs several vertices with next-event estimation each; the history's dozen or
// so collisions cost a shadow ray each, and estimate the same light about as well
// (docs/precision.md).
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
// Shared light paths: light vertices nearer to a near-field vertex y than this share of
// the detector's near-field radius are left to a direction drawn at y (the 1 / r^2 of a
// vertex next to y, in a corner, has no finite variance); measured flat from 0.25 to 1.
constexpr double kSharedNearShare = 0.5;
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
  // Whether the near passes share the history's light vertices (no delta or null lobe in
  // the scene, and some detector has a near field).
  bool shares_light_vertices() const { return shared_near_; }
  // The local part's: the point-like lights' direct light.
  const ExactDirect* exact_part() const override { return local_.exact_part(); }

 private:
  // The forced walks of one pass for detector k, added to scores with factor `weight`.
  void specular_pass(std::size_t k, double weight, Rng& rng, HistoryScores& scores,
                     PathCounters& counters) const;
  // The near pass of detector k: light whose last diffuse reflection lies within the
  // detector's near field, by a backward walk, added to scores (and its local part).
  // With `vertices` (the history's light vertices), the pass shares them (see above).
  void near_pass(std::size_t k, Rng& rng, HistoryScores& scores, PathCounters& counters,
                 const std::vector<LightVertex>* vertices) const;
  // The non-delta light leaving vertex `hit` (material m, frame sf) against tracing
  // direction dir, read by importance (imp, imp_scalar): next-event estimation and a walk on
  // from a non-delta direction, combined by MIS; without walk_on next-event estimation
  // alone, at full weight (the light straight from the lights).
  void light_from_vertex(const Hit& hit, const Material& m, const SurfaceFrame& sf, const Vec3& dir,
                         const Importance& imp, double imp_scalar, Rng& rng, WalkScore& score,
                         PathCounters& counters, bool walk_on = true) const;
  // The light the history's light vertices at least `r_min` from near-field vertex y (hit)
  // send there, read towards the detector along -dir.
  void gather_light_vertices(const Hit& hit, const Material& m, const SurfaceFrame& sf,
                             const Vec3& dir, const Importance& imp, double imp_scalar,
                             double r_min, const std::vector<LightVertex>& vertices,
                             WalkScore& score, PathCounters& counters) const;

  const Scene& scene_;
  TransportOptions options_;
  LocalEstimator local_;
  BackwardWalker walker_;
  std::vector<double> split_;               // passes per history, per detector
  std::vector<double> near_radius_;         // per detector, its near field's (0: none)
  std::vector<std::uint64_t> stream_keys_;  // each detector's walks draw from their own stream
  bool specular_part_;                      // some material has a delta or null lobe
  bool shared_near_;                        // near passes share the light vertices
  bool per_detector_;  // some detector has a pinhole, mirror images or a specular part
  // The point-like lights seen at each detector through mirror images: no random number
  // is drawn for them, so they are a constant of the run.
  std::vector<WalkScore> point_images_;
  // Their breakdown by light: [detector][light] (empty with one light).
  std::vector<std::vector<double>> point_images_by_light_;
};

}  // namespace stokeslux
