#pragma once
// The console table of a run: per detector E_pol, E_scalar, dE (each ± one standard
// error), the relative difference and the direct part.

#include <string>

#include "scene/results.h"
#include "scene/scene.h"

namespace stokeslux {

std::string results_table(const Scene& scene, const RunResult& r);

}  // namespace stokeslux
