#include "io/results_csv.h"

#include <fmt/format.h>

#include "io/csv_cell.h"
#include "results/quantities.h"

namespace stokeslux {

std::string results_csv(const Scene& scene, const RunResult& r) {
  bool any_luminance = false;
  for (const PointDetector& d : scene.detectors)
    any_luminance = any_luminance || d.luminance();
  const std::string unit = any_luminance ? "lx or cd/m^2" : "lx";
  std::vector<const Quantity*> quantities;
  for (const Quantity& q : reported_quantities())
    if (in_json(q, r)) quantities.push_back(&q);
  std::string s =
      "detector,type,grid,i,j,x (m),y (m),z (m),normal_x (1),normal_y (1),normal_z (1),unit";
  for (const Quantity* q : quantities) {
    const std::string key = q->csv_key ? q->csv_key : q->key;
    // rel_diff is a ratio; every other quantity is an illuminance (or a luminance).
    const std::string u = key == "rel_diff" ? "1" : unit;
    s += fmt::format(",{0} ({1}),{0}_err ({1})", key, u);
  }
  s += ",R (1),FOM (1/s)\n";
  // Which grid, and where in it, each detector is.
  std::vector<int> grid_of(scene.detectors.size(), -1);
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    const DetectorGrid& grid = scene.grids[g];
    for (std::size_t k = 0; k < static_cast<std::size_t>(grid.nx) * grid.ny; ++k)
      grid_of[grid.first + k] = static_cast<int>(g);
  }
  for (std::size_t k = 0; k < r.detectors.size(); ++k) {
    const PointDetector& p = scene.detectors[k];
    const DetectorResult& d = r.detectors[k];
    std::string where = ",,";
    const char* type = p.luminance() ? "luminance" : "illuminance";
    if (grid_of[k] >= 0) {
      const DetectorGrid& grid = scene.grids[grid_of[k]];
      const std::size_t at = k - grid.first;
      where = fmt::format("{},{},{}", csv_cell(grid.name), at / grid.ny, at % grid.ny);
      type = "grid";
    }
    s += fmt::format("{},{},{},{},{},{},{},{},{},{}", csv_cell(p.name), type, where, p.position.x,
                     p.position.y, p.position.z, p.normal.x, p.normal.y, p.normal.z,
                     p.luminance() ? "cd/m^2" : "lx");
    for (const Quantity* q : quantities) {
      const Estimate e = q->get(d);
      s += fmt::format(",{},{}", e.mean, e.err);
    }
    const double R = relative_error(d, r.settings.transport.polarized);
    s += fmt::format(",{},{}\n", R, figure_of_merit(R, r.seconds));
  }
  return s;
}

}  // namespace stokeslux
