#include "io/sweep_output.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/results_json.h"

namespace stokeslux {

std::string format_with_error(double mean, double err) {
  if (!(err > 0)) return fmt::format("{:.6g} ± 0", mean);
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(err))), 0, 12);
  return fmt::format("{:.{}f} ± {:.{}f}", mean, decimals, err, decimals);
}

std::string sweep_markdown(const Scene& scene, const Sweep& sweep) {
  std::string s = fmt::format(
      "# Sweep of `{}` in `{}`\n\n"
      "Illuminance in lux, ± one standard error. dE = E_pol - E_scalar on the same paths.\n\n"
      "| {} | detector | E_pol | E_scalar | dE | dE / E_scalar (%) | E_direct |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n",
      sweep.key, sweep.scene_path, sweep.key);
  for (const SweepPoint& p : sweep.points)
    for (std::size_t i = 0; i < p.result.detectors.size(); ++i) {
      const DetectorResult& d = p.result.detectors[i];
      const Estimate rel = relative_difference(d);
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.value, scene.detectors[i].name,
                       format_with_error(d.pol.mean, d.pol.err),
                       format_with_error(d.scalar.mean, d.scalar.err),
                       format_with_error(d.diff.mean, d.diff.err),
                       format_with_error(100 * rel.mean, 100 * rel.err),
                       format_with_error(d.direct.mean, d.direct.err));
    }
  s += "\n| " + sweep.key + " | histories | seconds | histories/s |\n| --- | --- | --- | --- |\n";
  for (const SweepPoint& p : sweep.points)
    s += fmt::format("| {} | {} | {:.1f} | {:.3g} |\n", p.value, p.result.histories,
                     p.result.seconds, p.result.histories / std::max(p.result.seconds, 1e-9));
  return s;
}

std::string sweep_csv(const Scene& scene, const Sweep& sweep) {
  std::string s =
      "param,value,detector,x,y,z,E_pol,E_pol_err,E_scalar,E_scalar_err,dE,dE_err,rel_diff,"
      "rel_diff_err,E_direct,E_direct_err,E_indirect,E_indirect_err,histories,seconds\n";
  for (const SweepPoint& p : sweep.points)
    for (std::size_t i = 0; i < p.result.detectors.size(); ++i) {
      const DetectorResult& d = p.result.detectors[i];
      const PointDetector& det = scene.detectors[i];
      const Estimate rel = relative_difference(d);
      s += fmt::format(
          "{},{},{},{},{},{},{:.9g},{:.3g},{:.9g},{:.3g},{:.6g},{:.3g},{:.6g},{:.3g},"
          "{:.9g},{:.3g},{:.9g},{:.3g},{},{:.3f}\n",
          sweep.key, p.value, det.name, det.position.x, det.position.y, det.position.z, d.pol.mean,
          d.pol.err, d.scalar.mean, d.scalar.err, d.diff.mean, d.diff.err, rel.mean, rel.err,
          d.direct.mean, d.direct.err, d.indirect.mean, d.indirect.err, p.result.histories,
          p.result.seconds);
    }
  return s;
}

std::string sweep_json(const Scene& scene, const Sweep& sweep) {
  nlohmann::ordered_json j;
  j["scene"] = sweep.scene_path;
  j["param"] = sweep.key;
  j["runs"] = nlohmann::ordered_json::array();
  for (const SweepPoint& p : sweep.points) {
    nlohmann::ordered_json r = results_to_json(scene, p.result, sweep.scene_path);
    r["value"] = p.value;
    j["runs"].push_back(r);
  }
  return j.dump(2) + "\n";
}

}  // namespace stokeslux
