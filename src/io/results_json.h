#pragma once
// The results JSON of DESIGN.md (`run --out`).

#include <nlohmann/json.hpp>
#include <string>

#include "scene/results.h"
#include "scene/scene.h"

namespace stokeslux {

// Top level: histories, seconds, threads, seed, estimator, polarization, scene, counters,
// and `detectors` with name, position, normal, E_pol(_err), E_scalar(_err), dE(_err),
// rel_diff(_err), E_direct(_err), E_indirect(_err), and for the complete estimator the pure
// local estimate's part E_pol_local, E_scalar_local and what it misses, missed_by_local. Quantities
// a run did not compute (E_pol with polarization off, E_scalar with it on, dE unless both) are left
// out.
nlohmann::ordered_json results_to_json(const Scene& scene, const RunResult& r,
                                       const std::string& scene_path);

}  // namespace stokeslux
