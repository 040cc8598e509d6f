#pragma once
// A calculation grid as a table (`run --out FILE.json` writes FILE_GRID.csv per grid): a
// row per point with its indices i (along u) and j (along v), its room coordinates x, y, z
// (m), and every quantity the run computed with its standard error (lx; rel_diff a
// ratio), in the columns of the CSV of results (results/quantities.h). Lines starting
// with '#' before the header describe the grid, its metrics, the scene's extent and the
// lights' positions, for pictures (tools/plot_grid.py) and for readers such as
// pandas.read_csv(path, comment='#').

#include <string>

#include "results/results.h"
#include "scene/scene.h"

namespace stokeslux {

std::string grid_csv(const Scene& scene, const RunResult& r, std::size_t grid);

}  // namespace stokeslux
