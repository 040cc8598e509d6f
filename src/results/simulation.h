#pragma once
// How a scene is to be simulated: the `simulation` block of a scene file. Kept with the
// scene so that the io layer can read it and the transport layer obey it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace stokeslux {

enum class EstimatorKind { local, complete, backward, direct };
enum class PolarizationMode { on, off, both };
enum class StopReason { histories, target_rel_error, time_limit, unscored, interrupted };
// What target_rel_error applies to.
enum class TargetQuantity { primary, pol, scalar, diff };

const char* estimator_name(EstimatorKind k);
const char* polarization_name(PolarizationMode m);
const char* stop_reason_name(StopReason r);
const char* target_quantity_name(TargetQuantity q);  // "E" (E_pol, else E_scalar), ...

// What rides along each path and how paths end.
struct TransportOptions {
  bool polarized = true;  // Stokes vectors
  bool scalar = true;     // polarization-blind intensity on the same path
  // Russian roulette below this fraction of the source flux: survive with probability
  // weight / (threshold * flux) and carry weight / probability (unbiased).
  double roulette_threshold = 0.1;
  // ... but only from this many reflections on: weak early reflections (4 % off glass)
  // often lead to strong sources, and rouletting them would multiply their variance.
  int roulette_depth = 3;
  // Light reaching a detector or a non-delta vertex of a backward path through a chain of
  // at most this many planar specular reflections is connected by mirror images (area and
  // point-like lights; point-like ones always through at least one); longer chains are
  // found by hitting the light. 0: area lights only by hitting.
  int specular_chain_depth = 1;
  // The same for point-like lights (at least 1): simulation.specular_chain_depth: auto (the
  // default) sets it per scene to the longest chain through which such a light can reach a
  // detector (scene/specular_chains.h), a number sets both.
  int point_chain_depth = 1;
  // complete: specular-part passes (detector walks) per history and detector, each scoring
  // 1 / split of its result; a fraction is a probability. 0: balanced per detector from the
  // pilot round's variances and costs (CompleteEstimator::balance).
  double specular_split = 0;
  // complete: the radius (m) of every detector's near field, whose last reflections the
  // near passes count instead of the local estimate (CompleteEstimator); 0: none; below 0
  // (auto, the default): per detector, from the distances it sees (near_field_radii()).
  double near_field_radius = -1;
  int max_bounces = 1000;  // safety stop for lossless scenes; counted as `truncated`
  // A third, scalar model on the scalar paths, by per-lobe reweighting (Scene::reweighted):
  // the constant mirror of compare_mirror, the "standard modelling" the paper may have
  // compared with.
  bool reweighted = false;
};

// RQMC's randomizations: their means' scatter is the standard error, itself uncertain by
// about 1 / sqrt(2 (R - 1)) of itself (13 % for 32).
inline constexpr int kDefaultRandomizations = 32;
inline constexpr int kMaxRandomizations = 1024;
// Detectors x randomizations at most (each randomization keeps its sums of every bin).
inline constexpr std::size_t kMaxRandomizationBins = std::size_t(1) << 21;

struct SimulationSettings {
  // The number of histories; with a target or a time limit, the most the run may take
  // (unlimited unless given).
  std::uint64_t histories = 1000000;
  bool histories_given = false;
  // Stop when the relative error of `target_quantity` is below this at every detector
  // named in `target_detectors` (all when empty); 0: off. A detector never scored has not
  // converged.
  double target_rel_error = 0;
  TargetQuantity target_quantity = TargetQuantity::primary;
  std::vector<std::string> target_detectors;
  double time_limit = 0;      // seconds of wall time; 0: off
  double compare_mirror = 0;  // > 0: the mirror model's reflectance (transport.reweighted)
  // EN 12464-1's maintenance factor: the lights' flux is multiplied by it, so that every
  // value reported is maintained (at the end of the maintenance cycle). 1: as new.
  double maintenance_factor = 1;

  std::uint64_t seed = 1;
  // simulation.sampler: rqmc: randomized quasi-Monte Carlo with this many independent
  // randomizations (core/history_streams.h); 0 (sampler: random): independent histories.
  int randomizations = 0;
  // complete: no light is missed (the paper's pure local estimate misses every path whose
  // last reflection is specular; it stays for the paper's method).
  EstimatorKind estimator = EstimatorKind::complete;
  // estimator: auto. The run first traces a short pilot with each estimator that finds
  // all the light in the scene and goes on with the one that reaches a given error soonest
  // (run/estimator_choice.h); `estimator` stays complete until then (what the scene is
  // checked against).
  bool estimator_auto = false;
  // What the scene asks for: "auto", or the estimator's name.
  const char* estimator_label() const {
    return estimator_auto ? "auto" : estimator_name(estimator);
  }
  PolarizationMode polarization = PolarizationMode::both;
  TransportOptions transport;  // polarized/scalar follow `polarization`

  std::uint64_t max_histories() const {
    const bool open_ended = target_rel_error > 0 || time_limit > 0;
    return open_ended && !histories_given ? std::uint64_t(1) << 53 : histories;
  }

  void set_polarization(PolarizationMode m) {
    polarization = m;
    transport.polarized = m != PolarizationMode::off;
    transport.scalar = m != PolarizationMode::on;
  }
};

}  // namespace stokeslux
