#pragma once
// The tidy table of a run (`run --out FILE.json` also writes FILE.csv): one row per
// detector, grid points included, in the order of the JSON's `detectors`, every quantity
// the JSON gives with its standard error in columns, the unit of each column in its
// heading: "E_pol (lx)", "x (m)". A luminance detector's quantities are luminances; its
// `unit` cell says cd/m^2 (and the headings "lx or cd/m^2" when the scene has one).
// Columns: detector, type (illuminance, luminance or grid), grid, i, j (a grid point's
// name and indices; empty for others), x, y, z, normal_x, normal_y, normal_z (a luminance
// detector's view direction), unit, then each quantity of results/quantities.h the run
// computed and its _err, then R and FOM. Numbers are written in full (shortest
// round-trip), so the CSV and the JSON hold the same values.

#include <string>

#include "results/results.h"
#include "scene/scene.h"

namespace stokeslux {

std::string results_csv(const Scene& scene, const RunResult& r);

}  // namespace stokeslux
