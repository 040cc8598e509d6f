#pragma once
// What a simulation produces (the docs/results.md): per detector the mean
// and standard error of the polarized and scalar illuminance, their paired difference,
// the direct and the indirect part, and counters of what the paths did.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/simulation.h"
#include "scene/glare.h"

namespace stokeslux {

struct Estimate {
  double mean = 0, err = 0;  // err: one standard error
};

// MCNP-style statistical checks of a tally's E (E_pol, or E_scalar without polarized
// transport): whether its error can be trusted, not only how large it is (run/checks.h).
// The trend checks need at least four snapshots in the second half of the run (8,192
// histories); with fewer they are not judged (`trend_points` < 4).
struct TallyChecks {
  bool passed = false;  // every check judged passed
  bool scored = false;  // some history scored
  bool exact = false;   // every history scored the same (to round-off): passed, R is round-off
  double mean = 0, R = 0, vov = 0, fom = 0;
  double tail_slope = 0;  // n of f(x) ~ x^-n over the largest scores (10: no tail seen)
  int tail_points = 0;    // scores the slope was fitted to (0: not judged, too few histories)
  double r_decline = 0;   // d ln R / d ln N over the second half (ideal -0.5)
  double fom_trend = 0;   // d ln FOM / d ln N over the second half (ideal 0)
  int trend_points = 0;
  bool r_ok = false, vov_ok = false, tail_ok = false, r_decline_ok = false, fom_trend_ok = false;
  bool trends_judged() const { return trend_points >= 4; }
};

struct DetectorResult {
  Estimate pol, scalar, diff, direct, indirect;  // lux; diff = pol - scalar on the same paths
  // The paper's pure local estimate on the same histories (estimators local and complete).
  Estimate local_pol, local_scalar;
  Estimate missed;  // E - E_local (polarized, or scalar without polarized transport)
  // The reweighted scalar model on the same paths (the constant mirror of compare_mirror:
  // E_mirror) and E_scalar minus it (dE_angular, the effect of Fresnel's angular dependence
  // as against the constant mirror).
  Estimate reweighted, reweighted_diff;
  double cov_diff_scalar = 0;  // covariance of the means of dE and E_scalar
  TallyChecks checks;
  // dE's (runs with both transports; results/checks.h says how they differ from E's).
  std::optional<TallyChecks> diff_checks;
  // E (E_pol, or E_scalar without polarized transport) from each light, in the scene's
  // order, adding up to E (rounding aside); empty where the run has no breakdown
  // (Scene's light_breakdown_rows: one light, grid points).
  std::vector<Estimate> by_light;
};

// dE / E_scalar, the relative effect of polarization, with its standard error (first-order
// propagation, with the covariance of dE and E_scalar: both ride the same paths).
Estimate relative_difference(const DetectorResult& d);

// R = standard error / mean of E_pol (E_scalar without polarized transport); 0 if E = 0.
double relative_error(const DetectorResult& d, bool polarized);
// MCNP's figure of merit 1 / (R^2 T) with T the run's wall time; 0 where R = 0.
double figure_of_merit(double rel_error, double seconds);

struct PathCounters {
  std::uint64_t collisions = 0;
  std::uint64_t shadow_rays = 0;
  std::uint64_t contributions = 0;  // scores added to a detector (shadow rays that passed, hits)
  std::uint64_t leaked = 0;         // rays that left the scene without hitting anything
  std::uint64_t truncated = 0;      // histories stopped by the bounce limit (a bias if not 0)
  // The work (rays cast: collisions plus shadow rays) of complete's two parts, and the
  // specular-part passes made, for balancing them (CompleteEstimator::balance).
  std::uint64_t local_work = 0, split_work = 0, split_passes = 0;
  std::uint64_t mirror_nodes = 0;  // mirror-tree nodes tested (MirrorTree::for_each_candidate)

  void merge(const PathCounters& o) {
    mirror_nodes += o.mirror_nodes;
    local_work += o.local_work;
    split_work += o.split_work;
    split_passes += o.split_passes;
    collisions += o.collisions;
    shadow_rays += o.shadow_rays;
    contributions += o.contributions;
    leaked += o.leaked;
    truncated += o.truncated;
  }
};

// The lighting metrics of a grid (EN 12464-1): average, minimum, maximum and uniformity
// U0 = E_min / E_avg. The average's error comes from the per-history grid average (it
// accounts for the correlation between points); E_min and E_max are the points with the
// smallest and largest mean, with those points' errors (the minimum of noisy estimates is
// biased low by a fraction of them); U0's error is propagated from both.
// Under a sky alone (no sun, no other light), the daylight factors of EN 17037 too, in %:
// DF = 100 E / E_out, E_out the sky's unobstructed horizontal illuminance (exact): the
// average, the median (the DF reached on half the points) and the DF reached on 95 % of
// them (the 5th percentile), each a point's own value with its error.
struct GridMetrics {
  Estimate avg, min, max, u0;
  bool has_df = false;
  Estimate df_avg, df_median, df_95;
};

struct GridResult {
  GridMetrics pol, scalar;
  TallyChecks checks;  // of the per-history grid average of E
  // With polarization both: E_avg_pol - E_avg_scalar on the same paths, its own error.
  bool has_diff = false;
  Estimate diff;
};

// A glare observer's rating (scene/glare.h). The background luminance is the eye's
// indirect illuminance (E - E_direct at its detector) over pi, with that estimate's error;
// the rating's error is propagated from it (the sum over the luminaires is exact):
// err(UGR) = 8 / ln 10 * err(E_ind) / E_ind.
struct GlareResult {
  std::string name;
  std::size_t detector = 0;
  Estimate ugr;         // NaN where not defined (no luminaire seen, no indirect light)
  Estimate background;  // L_b, cd/m^2
  GlareView view;
};

// A camera's image (scene/camera.h): per pixel, row by row from the top left, the Stokes
// vector of the luminance in the camera's frame (cd/m^2; S0..S3, empty without polarized
// transport) and the scalar luminance on the same paths (empty without scalar transport),
// each the mean of the pixel's samples with its standard error.
struct CameraResult {
  std::string name;
  int width = 0, height = 0, samples = 0;
  int randomizations = 0;  // sampler: rqmc: a pixel's (run/camera_render.h); 0: none
  double seconds = 0;
  std::array<std::vector<Estimate>, 4> stokes;
  std::vector<Estimate> scalar;
  // S0 - L_scalar on the same paths, with the paired difference's own (smaller) error;
  // empty unless both transports ran.
  std::vector<Estimate> diff;
  PathCounters counters;

  // The image's mean luminance (S0, or L_scalar without polarized transport) with its
  // error: the pixels draw from streams of their own, so their errors add in quadrature.
  Estimate mean_luminance() const {
    const std::vector<Estimate>& lum = stokes[0].empty() ? scalar : stokes[0];
    double sum = 0, var = 0;
    for (const Estimate& e : lum) {
      sum += e.mean;
      var += e.err * e.err;
    }
    const double n = lum.empty() ? 1.0 : static_cast<double>(lum.size());
    return {sum / n, std::sqrt(var) / n};
  }
};

// What estimator: auto measured and picked (run/estimator_choice.h): per candidate, its
// pilot's histories and seconds and the RMS over the detectors of E's relative error.
struct EstimatorTrial {
  EstimatorKind estimator = EstimatorKind::complete;
  std::uint64_t histories = 0;
  double seconds = 0, rms_rel_error = 0;
  // seconds x (RMS / 1 %)^2: the time the pilot predicts to 1 % RMS (error ~ 1 / sqrt(work)).
  double seconds_to_one_percent() const {
    const double r = rms_rel_error / 0.01;
    return seconds * r * r;
  }
};
struct EstimatorChoice {
  bool made = false;  // the run's estimator was auto
  EstimatorKind picked = EstimatorKind::complete;
  std::vector<EstimatorTrial> trials;
};

struct RunResult {
  std::uint64_t histories = 0;
  double seconds = 0;
  int threads = 0;  // per MPI rank
  int ranks = 1;    // MPI ranks
  SimulationSettings settings;
  StopReason stop_reason = StopReason::histories;
  std::vector<DetectorResult> detectors;  // in the order of Scene::detectors
  std::vector<GridResult> grids;          // in the order of Scene::grids
  std::vector<GlareResult> glare;         // in the order of Scene::observers
  std::vector<CameraResult> cameras;      // in the order of Scene::cameras
  bool has_local_part = false;            // local_pol / local_scalar are filled

  // The estimate contains the pure local estimate as a part worth showing beside it.
  bool reports_local_part() const {
    return has_local_part && settings.estimator != EstimatorKind::local;
  }
  PathCounters counters;
  // complete: the specular-part passes per history at each detector (specular_split).
  std::vector<double> specular_split;
  // The point-like lights' direct light computed exactly (estimators local, complete,
  // backward): [light][detector] E (E_pol, or E_scalar without polarized transport), an
  // empty row for an area light; empty where nothing was computed exactly.
  std::vector<std::vector<double>> direct_by_light;
  // Under a sky alone: its unobstructed horizontal illuminance (lx), the daylight factor's
  // denominator; 0 otherwise (no daylight factor is reported).
  double daylight_reference = 0;
  EstimatorChoice estimator_choice;  // made: settings.estimator is the one auto picked
};

}  // namespace stokeslux
