#pragma once
// The results JSON of docs/results.md (`run --out`).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "results/results.h"
#include "scene/light_report.h"
#include "scene/scene.h"

namespace stokeslux {

// Top level: histories, seconds, threads, seed, estimator, polarization, scene, counters,
// and `detectors` with name, position, normal, E_pol(_err), E_scalar(_err), dE(_err),
// rel_diff(_err), E_direct(_err), E_indirect(_err), and for the complete estimator the pure
// local estimate's part E_pol_local, E_scalar_local and what it misses, missed_by_local. Quantities
// a run did not compute (E_pol with polarization off, E_scalar with it on, dE unless both) are left
// out. Each detector also has `checks`, the statistical checks of its E (checks_to_json).
nlohmann::ordered_json results_to_json(const Scene& scene, const RunResult& r,
                                       const std::string& scene_path);
// The same JSON (as dump(2) writes it) streamed a detector at a time, so that a grid of a
// million points does not need its whole document in memory.
void write_results_json(std::ostream& out, const Scene& scene, const RunResult& r,
                        const std::string& scene_path);

// The luminaire report of every light (scene/light_report.h): the JSON `lights`.
nlohmann::ordered_json lights_json(const Scene& scene);

// passed, scored, mean, R, R_ok, VOV, VOV_ok, FOM, tail_slope, tail_points, tail_slope_ok,
// trend_points, R_decline, R_decline_ok, FOM_trend, FOM_trend_ok (null when not judged).
nlohmann::ordered_json checks_to_json(const TallyChecks& c);

}  // namespace stokeslux
