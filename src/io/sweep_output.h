#pragma once
// What `stokeslux sweep` writes: a Markdown table, a CSV (one row per parameter value and
// detector) and a JSON with every run's full results.

#include <string>
#include <vector>

#include "scene/results.h"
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

// "317.58 ± 0.21" with as many decimals as the error warrants (two significant digits).
std::string format_with_error(double mean, double err);

}  // namespace stokeslux
