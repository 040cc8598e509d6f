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
  std::string s =
      fmt::format("{:<{}}  {:>22}  {:>22}  {:>20}  {:>18}  {:>20}", "detector", width, "E_pol (lx)",
                  "E_scalar (lx)", "dE (lx)", "dE/E_scalar (%)", "E_direct (lx)");
  if (local) s += fmt::format("  {:>22}  {:>20}", "local estimate (lx)", "missed by local");
  s += "\n";
  for (std::size_t i = 0; i < r.detectors.size(); ++i) {
    const DetectorResult& d = r.detectors[i];
    s += fmt::format("{:<{}}  {:>22}  {:>22}  {:>20}  {:>18}  {:>20}", scene.detectors[i].name,
                     width, cell(t.polarized, d.pol), cell(t.scalar, d.scalar), cell(both, d.diff),
                     cell(both, relative_difference(d), 100), cell(true, d.direct));
    if (local)
      s += fmt::format("  {:>22}  {:>20}", cell(true, t.polarized ? d.local_pol : d.local_scalar),
                       cell(true, d.missed));
    s += "\n";
  }
  s += fmt::format(
      "{} histories in {} ({:.3g} histories/s) on {} threads; estimator {}, polarization {}, "
      "seed {}; {} collisions, {} shadow rays, {} rays left the scene",
      r.histories, format_duration(r.seconds), r.histories / std::max(r.seconds, 1e-9), r.threads,
      estimator_name(r.settings.estimator), polarization_name(r.settings.polarization),
      r.settings.seed, r.counters.collisions, r.counters.shadow_rays, r.counters.leaked);
  if (r.counters.truncated)
    s += fmt::format("; WARNING: {} histories hit the bounce limit (biased low)",
                     r.counters.truncated);
  return s + "\n";
}

}  // namespace stokeslux
