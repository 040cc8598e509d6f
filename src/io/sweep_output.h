#pragma once
// What `stokeslux sweep` writes: a Markdown table, a CSV (one row per parameter value and
// detector) and a JSON with every run's full results.

#include <string>
#include <vector>

#include "results/format.h"
#include "results/results.h"
#include "scene/scene.h"

namespace stokeslux {

struct SweepPoint {
  std::string value;  // the parameter value as given on the command line
  RunResult result;
};

struct Sweep {
  std::string scene_path;
  std::string key;  // the swept scene key
  std::vector<SweepPoint> points;
};

std::string sweep_markdown(const Scene& scene, const Sweep& sweep);
std::string sweep_csv(const Scene& scene, const Sweep& sweep);
std::string sweep_json(const Scene& scene, const Sweep& sweep);

}  // namespace stokeslux
