#include "cli/results_table.h"

#include <algorithm>

#include <fmt/format.h>

#include "io/sweep_output.h"
#include "run/progress_reporter.h"

namespace stokeslux {

std::string results_table(const Scene& scene, const RunResult& r) {
  const TransportOptions& t = r.settings.transport;
  std::size_t width = 8;
  for (const PointDetector& d : scene.detectors)
    width = std::max(width, d.name.size());
  auto cell = [&](bool on, const Estimate& e, double scale = 1) {
    return on ? format_with_error(scale * e.mean, scale * e.err) : std::string("-");
  };
  const bool local = r.reports_local_part();
  const bool both = t.polarized && t.scalar;
  std::string s = fmt::format("{:<{}}  {:>22}  {:>22}  {:>20}  {:>18}  {:>20}  {:>7}  {:>9}",
                              "detector", width, "E_pol (lx)", "E_scalar (lx)", "dE (lx)",
                              "dE/E_scalar (%)", "E_direct (lx)", "R (%)", "FOM (1/s)");
  if (local) s += fmt::format("  {:>22}  {:>20}", "local estimate (lx)", "missed by local");
  const bool mirror = t.mirror_model;
  if (mirror) s += fmt::format("  {:>22}  {:>22}", "E_mirror (lx)", "E_scalar - E_mirror");
  s += "\n";
  std::vector<bool> in_grid(r.detectors.size(), false);
  for (const DetectorGrid& g : scene.grids)
    for (std::size_t k = g.first; k < g.first + static_cast<std::size_t>(g.nx) * g.ny; ++k)
      in_grid[k] = true;
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    if (in_grid[i]) continue;  // grids are summarized below; their points are in the JSON
    const DetectorResult& d = r.detectors[i];
    const double R = relative_error(d, t.polarized);
    s += fmt::format("{:<{}}  {:>22}  {:>22}  {:>20}  {:>18}  {:>20}  {:>7.3g}  {:>9.3g}",
                     scene.detectors[i].name, width, cell(t.polarized, d.pol),
                     cell(t.scalar, d.scalar), cell(both, d.diff),
                     cell(both, relative_difference(d), 100), cell(true, d.direct), 100 * R,
                     figure_of_merit(R, r.seconds));
    if (local)
      s += fmt::format("  {:>22}  {:>20}", cell(true, t.polarized ? d.local_pol : d.local_scalar),
                       cell(true, d.missed));
    if (mirror) s += fmt::format("  {:>22}  {:>22}", cell(true, d.mirror), cell(true, d.angular));
    s += "\n";
  }
  for (std::size_t g = 0; g < r.grids.size(); ++g) {
    const GridResult& m = r.grids[g];
    auto line = [&](const char* what, const GridMetrics& x) {
      return fmt::format(
          "  {}: E_avg {} lx, E_min {} lx, E_max {} lx, U0 {}\n", what,
          format_with_error(x.avg.mean, x.avg.err), format_with_error(x.min.mean, x.min.err),
          format_with_error(x.max.mean, x.max.err), format_with_error(x.u0.mean, x.u0.err));
    };
    s += fmt::format("grid {} ({} x {} points):\n", scene.grids[g].name, scene.grids[g].nx,
                     scene.grids[g].ny);
    if (t.polarized) s += line("with polarization   ", m.pol);
    if (t.scalar) s += line("without polarization", m.scalar);
  }
  s += fmt::format(
      "{} histories in {} ({:.3g} histories/s) on {} thread{}; estimator {}, polarization {}, "
      "seed {}; {} collisions, {} shadow rays, {} detector contributions, {} rays left the scene",
      r.histories, format_duration(r.seconds), r.histories / std::max(r.seconds, 1e-9), r.threads,
      r.threads == 1 ? "" : "s", estimator_name(r.settings.estimator),
      polarization_name(r.settings.polarization), r.settings.seed, r.counters.collisions,
      r.counters.shadow_rays, r.counters.contributions, r.counters.leaked);
  if (!r.specular_split.empty()) {
    const auto [lo, hi] = std::minmax_element(r.specular_split.begin(), r.specular_split.end());
    s += *lo == *hi ? fmt::format("; specular-part passes per history {:.3g}", *lo)
                    : fmt::format("; specular-part passes per history {:.3g} to {:.3g}", *lo, *hi);
  }
  if (r.stop_reason == StopReason::target_rel_error)
    s += fmt::format("; stopped at the target relative error {:.3g} %",
                     100 * r.settings.target_rel_error);
  if (r.stop_reason == StopReason::time_limit)
    s += fmt::format("; stopped at the time limit of {}", format_duration(r.settings.time_limit));
  if (r.counters.truncated)
    s += fmt::format("; WARNING: {} histories hit the bounce limit (biased low)",
                     r.counters.truncated);
  return s + "\n";
}

}  // namespace stokeslux
