#include "run/estimator_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/bytes.h"

namespace stokeslux {

std::vector<EstimatorKind> auto_candidates(const Scene& scene) {
  std::vector<EstimatorKind> out = {EstimatorKind::complete, EstimatorKind::backward};
  const bool specular =
      std::any_of(scene.materials.begin(), scene.materials.end(),
                  [](const Material& m) { return m.has_delta_reflection() || m.refracts(); });
  const bool pinholes = std::any_of(scene.detectors.begin(), scene.detectors.end(),
                                    [](const PointDetector& d) { return d.luminance(); });
  if (!specular && !pinholes) out.push_back(EstimatorKind::local);
  return out;
}

std::uint64_t pilot_histories(const SimulationSettings& sim) {
  return std::clamp<std::uint64_t>(sim.max_histories() / 128, 256, 4096);
}

namespace {

// E's estimate at a detector: E_pol, or E_scalar without polarized transport.
double primary_mean(const RunResult& r, const DetectorResult& d) {
  return r.settings.transport.polarized ? d.pol.mean : d.scalar.mean;
}

// The RMS over the bins of E's relative error; a bin this pilot left unscored where
// another scored it counts as 100 %.
double rms_rel_error(const RunResult& r, const std::vector<std::size_t>& bins,
                     const std::vector<char>& scored_anywhere) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t b : bins) {
    if (!scored_anywhere[b]) continue;
    const DetectorResult& d = r.detectors[b];
    const double rel = relative_error(d, r.settings.transport.polarized);
    sum += primary_mean(r, d) != 0 ? rel * rel : 1.0;
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0;
}

}  // namespace

EstimatorChoice choose_estimator(const Scene& scene, const RunSettings& settings) {
  EstimatorChoice choice;
  choice.made = true;
  Scene pilot_scene = scene;
  pilot_scene.cameras.clear();
  const std::vector<std::size_t> bins = target_bins(scene, settings.simulation);
  RunSettings pilot = settings;
  pilot.simulation.estimator_auto = false;
  pilot.simulation.histories = pilot_histories(settings.simulation);
  pilot.simulation.histories_given = true;
  pilot.simulation.target_rel_error = 0;
  pilot.simulation.time_limit = settings.simulation.time_limit / 10;
  // Shown as what they are: the pilots of estimator auto.
  std::string stage;
  if (settings.progress)
    pilot.progress = [&stage, &settings](const Progress& p) {
      Progress q = p;
      q.stage = stage;
      settings.progress(q);
    };
  pilot.checkpoint = nullptr;
  pilot.resume = nullptr;
  std::vector<RunResult> runs;
  for (EstimatorKind k : auto_candidates(scene)) {
    pilot.simulation.estimator = k;
    stage = std::string("estimator auto, pilot of ") + estimator_name(k);
    runs.push_back(run_simulation(pilot_scene, pilot));
  }
  std::vector<char> scored(scene.detectors.size(), 0);
  for (const RunResult& r : runs)
    for (std::size_t b : bins)
      scored[b] |= primary_mean(r, r.detectors[b]) != 0;
  double best = std::numeric_limits<double>::infinity();
  for (const RunResult& r : runs) {
    EstimatorTrial t;
    t.estimator = r.settings.estimator;
    t.histories = r.histories;
    t.seconds = r.seconds;
    t.rms_rel_error = rms_rel_error(r, bins, scored);
    // A pilot that scored nothing anywhere measures nothing: the first candidate stays.
    const double cost = t.seconds * t.rms_rel_error * t.rms_rel_error;
    if (cost < best) {
      best = cost;
      choice.picked = t.estimator;
    }
    choice.trials.push_back(t);
  }
  // Every rank goes on with the root's pick (the ranks' clocks differ).
  Team* team = settings.team;
  if (team && team->size() > 1) {
    ByteWriter out;
    if (team->root()) {
      out.put(choice.picked);
      for (const EstimatorTrial& t : choice.trials) {
        out.put(t.seconds);
        out.put(t.rms_rel_error);
      }
    }
    team->broadcast(out.bytes());
    ByteReader in(out.bytes());
    choice.picked = in.get<EstimatorKind>();
    for (EstimatorTrial& t : choice.trials) {
      t.seconds = in.get<double>();
      t.rms_rel_error = in.get<double>();
    }
  }
  return choice;
}

}  // namespace stokeslux
