#include "io/sweep_output.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/results_json.h"
#include "results/quantities.h"

namespace stokeslux {

namespace {

// Percentages of E: the relative polarization effect, and what the local estimate misses.
Estimate percent_of(const Estimate& part, const Estimate& whole) {
  if (whole.mean == 0) return {};
  return {100 * part.mean / whole.mean, 100 * part.err / whole.mean};
}

Estimate percent(const Estimate& e) {
  return {100 * e.mean, 100 * e.err};
}

std::string pm(const Estimate& e) {
  return format_with_error(e.mean, e.err);
}

}  // namespace

std::string sweep_markdown(const Scene& scene, const Sweep& sweep) {
  const bool local_part = !sweep.points.empty() && sweep.points[0].result.reports_local_part();
  const bool mirror =
      !sweep.points.empty() && sweep.points[0].result.settings.transport.mirror_model;
  std::string s = fmt::format(
      "# Sweep of `{}` in `{}`\n\n"
      "Illuminance in lux, ± one standard error. dE = E_pol - E_scalar on the same paths.\n",
      sweep.key, sweep.scene_path);
  if (local_part)
    s += "E_pol and E_scalar are the complete estimate; \"local\" is the paper's pure local\n"
         "estimate on the same histories, which misses every path whose last reflection\n"
         "before the detector is specular (\"missed\", in % of the complete E_pol).\n";
  if (mirror)
    s += fmt::format(
        "E_mirror is the polarization-blind mirror model on the same paths: every Fresnel lobe\n"
        "replaced by a constant reflectance {} at every angle; E_scalar - E_mirror (in % of\n"
        "E_mirror) is the effect of Fresnel's angular dependence.\n",
        sweep.points[0].result.settings.compare_mirror);
  s += fmt::format("\n| {} | detector | E_pol | E_scalar | dE | dE / E_scalar (%) |", sweep.key);
  if (local_part) s += " E_pol local | E_scalar local | missed (%) |";
  if (mirror) s += " E_mirror | E_scalar - E_mirror (%) |";
  s += " E_direct |\n|";
  const int columns = 7 + (local_part ? 3 : 0) + (mirror ? 2 : 0);
  for (int i = 0; i < columns; ++i)
    s += " --- |";
  s += "\n";
  for (const SweepPoint& p : sweep.points)
    for (std::size_t i = 0; i < p.result.detectors.size(); ++i) {
      const DetectorResult& d = p.result.detectors[i];
      s += fmt::format("| {} | {} | {} | {} | {} | {} |", p.value, scene.detectors[i].name,
                       pm(d.pol), pm(d.scalar), pm(d.diff), pm(percent(relative_difference(d))));
      if (local_part)
        s += fmt::format(" {} | {} | {} |", pm(d.local_pol), pm(d.local_scalar),
                         pm(percent_of(d.missed, d.pol)));
      if (mirror) s += fmt::format(" {} | {} |", pm(d.mirror), pm(percent_of(d.angular, d.mirror)));
      s += fmt::format(" {} |\n", pm(d.direct));
    }
  s += "\n| " + sweep.key + " | estimator | histories | seconds | histories/s |\n";
  s += "| --- | --- | --- | --- | --- |\n";
  for (const SweepPoint& p : sweep.points)
    s += fmt::format("| {} | {} | {} | {:.1f} | {:.3g} |\n", p.value,
                     estimator_name(p.result.settings.estimator), p.result.histories,
                     p.result.seconds, p.result.histories / std::max(p.result.seconds, 1e-9));
  return s;
}

std::string sweep_csv(const Scene& scene, const Sweep& sweep) {
  std::string s = "param,value,detector,x,y,z,";
  for (const Quantity& q : reported_quantities()) {
    const std::string key = q.csv_key ? q.csv_key : q.key;
    s += key + "," + key + "_err,";
  }
  s += "estimator,histories,seconds\n";
  for (const SweepPoint& p : sweep.points)
    for (std::size_t i = 0; i < p.result.detectors.size(); ++i) {
      const DetectorResult& d = p.result.detectors[i];
      const PointDetector& det = scene.detectors[i];
      s += fmt::format("{},{},{},{},{},{},", sweep.key, p.value, det.name, det.position.x,
                       det.position.y, det.position.z);
      for (const Quantity& q : reported_quantities()) {
        if (!in_csv(q, p.result)) {
          s += ",,";
          continue;
        }
        const Estimate e = q.get(d);
        s += fmt::format("{:.{}g},{:.3g},", e.mean, q.digits, e.err);
      }
      s += fmt::format("{},{},{:.3f}\n", estimator_name(p.result.settings.estimator),
                       p.result.histories, p.result.seconds);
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
