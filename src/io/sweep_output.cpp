#include "io/sweep_output.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/results_json.h"
#include "results/quantities.h"

namespace stokeslux {

std::string sweep_markdown(const Scene& scene, const Sweep& sweep) {
  std::string s = fmt::format(
      "# Sweep of `{}` in `{}`\n\n"
      "Illuminance in lux, ± one standard error{}.\n",
      sweep.key, sweep.scene_path,
      !sweep.points.empty() && sweep.points[0].result.settings.maintenance_factor < 1
          ? fmt::format("; maintained values (maintenance factor {:g})",
                        sweep.points[0].result.settings.maintenance_factor)
          : std::string());
  if (sweep.points.empty()) return s;
  // The columns and the legend come from the quantities table (results/quantities.h), as
  // the first run computed them; every point of a sweep computes the same ones.
  const RunResult& first = sweep.points[0].result;
  const std::vector<const Quantity*> quantities = table_quantities(first);
  for (const Quantity* q : quantities)
    if (const std::string note = q->note(first); !note.empty()) s += note + "\n";
  s += fmt::format("\n| {} | detector |", sweep.key);
  for (const Quantity* q : quantities)
    s += fmt::format(" {} |", table_heading(*q));
  s += "\n|";
  for (std::size_t i = 0; i < quantities.size() + 2; ++i)
    s += " --- |";
  s += "\n";
  for (const SweepPoint& p : sweep.points)
    for (std::size_t i = 0; i < p.result.detectors.size(); ++i) {
      s += fmt::format("| {} | {} |", p.value, scene.detectors[i].name);
      for (const Quantity* q : quantities) {
        const Estimate e = table_value(*q, p.result.detectors[i], p.result);
        s += fmt::format(" {} |", format_with_error(e.mean, e.err));
      }
      s += "\n";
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
