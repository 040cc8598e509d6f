#pragma once
// estimator: auto. Which estimator reaches a given error soonest depends on the scene: in
// a room lit by luminaires `complete` (every collision scores every point), under an
// overcast sky through a window `backward` (walks from the points find the window), in a
// room without specular surfaces the paper's `local`. The run first traces a pilot of the
// same histories with each estimator that finds all the light in the scene, measures its
// seconds and the RMS over the target detectors of E's relative error, and goes on with
// the one whose seconds x RMS^2 (its time to any given RMS) is least. The main run starts
// from history 0 as a run naming that estimator would, and gives its results to the bit;
// the pick itself rests on measured times, so a repeated run may pick another where two
// are close: the results say what was picked and what each pilot measured.

#include <vector>

#include "run/runner.h"

namespace stokeslux {

// The estimators auto tries on this scene: complete and backward, and local where no
// material reflects or refracts specularly and no detector is a luminance detector (there
// it misses nothing).
std::vector<EstimatorKind> auto_candidates(const Scene& scene);

// The histories of each pilot: 1/128 of the run's, between 256 and 4,096.
std::uint64_t pilot_histories(const SimulationSettings& sim);

// Runs the pilots (on every rank of settings.team, the root's pick shared) and picks.
// The pilots trace the detectors alone (no cameras), with no checkpoint or target, their
// progress shown as the pilots'; each stops at a tenth of the run's time limit, where it has one
// (the run gets what is left, at least half).
EstimatorChoice choose_estimator(const Scene& scene, const RunSettings& settings);

}  // namespace stokeslux
