// The efficiency benchmark (not a test): figures of merit of the estimators on the paper
// room, and how the cost per history grows with detectors and threads. Prints figures;
// run it with bench/run.sh. All timings of one table come from one process, one after
// another, so their ratios are meaningful even on a shared machine.

#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "io/scene_file.h"
#include "run/runner.h"

namespace {

using namespace stokeslux;

// The estimators as the paper compares them: without the third (mirror) model riding along.
const Override kNoMirror{"simulation.compare_mirror", "0"};

struct Measured {
  double histories_per_second = 0;
  double contributions_per_second = 0;
  double median_fom = 0;
  double us_per_history = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Measured measure(const SceneFile& f, EstimatorKind kind, double seconds, int threads) {
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.estimator = kind;
  s.simulation.histories_given = false;
  s.simulation.target_rel_error = 0;
  s.simulation.time_limit = seconds;
  s.threads = threads;
  const RunResult r = run_simulation(f.scene, s);
  std::vector<double> fom;
  for (const DetectorResult& d : r.detectors)
    fom.push_back(figure_of_merit(relative_error(d, true), r.seconds));
  Measured m;
  m.histories_per_second = r.histories / r.seconds;
  m.contributions_per_second = r.counters.contributions / r.seconds;
  m.median_fom = median(fom);
  m.us_per_history = 1e6 * r.seconds * r.threads / r.histories;  // core-microseconds
  return m;
}

// A floor grid of nx * ny detectors, as a --set value for `detectors`.
Override floor_grid(int nx, int ny) {
  std::string list = "[";
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      list += fmt::format("{}{{position: [{}, {}, 0], normal: [0, 0, 1]}}",
                          list.size() > 1 ? ", " : "", (i + 0.5) / nx, (j + 0.5) / ny);
  return {"detectors", list + "]"};
}

// Wall time to reach relative error `target` on E_pol at every detector (the run's own
// stopping rule, checked between rounds), capped at `cap` seconds; negative if not reached.
double time_to_target(const SceneFile& f, EstimatorKind kind, double target, double cap) {
  RunSettings s;
  s.simulation = f.settings;
  s.simulation.estimator = kind;
  s.simulation.histories_given = false;
  s.simulation.target_rel_error = target;
  s.simulation.time_limit = cap;
  s.threads = 0;
  const RunResult r = run_simulation(f.scene, s);
  return r.stop_reason == StopReason::target_rel_error ? r.seconds : -r.seconds;
}

void print_time_to_target(const std::string& scene, int repeats) {
  fmt::print("time to 0.1 % at all nine points (E_pol), median of {}, all threads\n", repeats);
  fmt::print("{:<6} {:<10} {:>3} {:>7} {:>12}\n", "a", "estimator", "K", "split", "seconds");
  const std::tuple<EstimatorKind, const char*, const char*> runs[] = {
      {EstimatorKind::complete, "0", "1"},    {EstimatorKind::complete, "0", "auto"},
      {EstimatorKind::complete, "1", "1"},    {EstimatorKind::complete, "1", "auto"},
      {EstimatorKind::complete, "2", "auto"}, {EstimatorKind::backward, "1", "-"},
      {EstimatorKind::backward, "2", "-"}};
  for (const char* a : {"0", "0.6", "1"})
    for (const auto& [kind, depth, split] : runs) {
      std::vector<Override> o = {{"materials.wall.specular_fraction", a},
                                 {"simulation.specular_chain_depth", depth},
                                 kNoMirror};
      if (kind == EstimatorKind::complete) o.push_back({"simulation.specular_split", split});
      const SceneFile f = load_scene_file(scene, o);
      std::vector<double> t;
      for (int i = 0; i < repeats; ++i)
        t.push_back(time_to_target(f, kind, 0.001, 120));
      const double m = median(t);
      fmt::print("{:<6} {:<10} {:>3} {:>7} {:>12}\n", a, estimator_name(kind), depth, split,
                 m >= 0 ? fmt::format("{:.3g}", m) : fmt::format("> {:.3g}", -m));
    }
  fmt::print("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stokeslux efficiency benchmark"};
  std::string scene = STOKESLUX_SOURCE_DIR "/examples/paper_room.yaml";
  double seconds = 4;
  app.add_option("--scene", scene, "the paper room scene");
  app.add_option("--seconds", seconds, "wall time per measurement")->check(CLI::PositiveNumber);
  bool only_target = false;
  app.add_flag("--time-to-target", only_target,
               "only the time to 0.1 % per a, estimator and specular_chain_depth");
  CLI11_PARSE(app, argc, argv);
  if (only_target) {
    print_time_to_target(scene, 3);
    return 0;
  }
  const int cores = omp_get_num_procs();
  fmt::print("stokeslux benchmark: {} s per measurement, {} threads unless stated\n\n", seconds,
             cores);

  const EstimatorKind kinds[] = {EstimatorKind::local, EstimatorKind::complete,
                                 EstimatorKind::backward, EstimatorKind::direct};
  for (const char* a : {"0", "0.6"}) {
    const SceneFile f =
        load_scene_file(scene, {{"materials.wall.specular_fraction", a}, kNoMirror});
    std::vector<Measured> m;
    for (EstimatorKind k : kinds)
      m.push_back(measure(f, k, seconds, 0));
    const double direct_fom = m.back().median_fom;
    fmt::print("paper room, a = {} (FOM = 1 / (R^2 T), R of E_pol, median over the 9 points)\n", a);
    fmt::print("{:<10} {:>14} {:>18} {:>14} {:>14}\n", "estimator", "histories/s",
               "contributions/s", "median FOM", "FOM / direct");
    for (std::size_t i = 0; i < m.size(); ++i)
      fmt::print("{:<10} {:>14.4g} {:>18.4g} {:>14.4g} {:>14.4g}\n", estimator_name(kinds[i]),
                 m[i].histories_per_second, m[i].contributions_per_second, m[i].median_fom,
                 m[i].median_fom / direct_fom);
    fmt::print("\n");
  }

  fmt::print("cost per history against the number of detectors (local, a = 0.6)\n");
  fmt::print("{:>10} {:>14} {:>20} {:>24}\n", "detectors", "histories/s", "core-us per history",
             "core-us per history/det");
  for (const auto& [nx, ny] : {std::pair{3, 3}, std::pair{10, 10}, std::pair{40, 25}}) {
    const SceneFile f = load_scene_file(
        scene, {{"materials.wall.specular_fraction", "0.6"}, kNoMirror, floor_grid(nx, ny)});
    const Measured m = measure(f, EstimatorKind::local, seconds, 0);
    fmt::print("{:>10} {:>14.4g} {:>20.4g} {:>24.4g}\n", nx * ny, m.histories_per_second,
               m.us_per_history, m.us_per_history / (nx * ny));
  }
  fmt::print("\n");

  fmt::print("cost of a local-estimate contribution by the kind of wall lobe (paper room)\n");
  fmt::print("{:<44} {:>14} {:>18} {:>16}\n", "walls", "histories/s", "contributions/s",
             "core-ns/contrib.");
  const std::pair<const char*, const char*> walls[] = {
      {"mix a = 0.6, smooth (Lambertian kernel)",
       "{type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}"},
      {"mix a = 0.6, rough GGX 0.3",
       "{type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5, roughness: 0.3}"},
      {"rough_fresnel aluminium 0.3", "{type: rough_fresnel, ior: aluminium, roughness: 0.3}"},
      {"coated_diffuse 0.669", "{type: coated_diffuse, ior: 1.5, diffuse_reflectance: 0.669}"}};
  for (const auto& [label, material] : walls) {
    const SceneFile f = load_scene_file(scene, {{"materials.wall", material}, kNoMirror});
    const Measured m = measure(f, EstimatorKind::local, seconds, 1);
    fmt::print("{:<44} {:>14.4g} {:>18.4g} {:>16.4g}\n", label, m.histories_per_second,
               m.contributions_per_second, 1e9 / m.contributions_per_second);
  }
  fmt::print("\n");

  fmt::print("threads (a = 0.6, 9 detectors)\n");
  fmt::print("{:<10} {:>8} {:>14} {:>16}\n", "estimator", "threads", "histories/s", "speed-up");
  const SceneFile f =
      load_scene_file(scene, {{"materials.wall.specular_fraction", "0.6"}, kNoMirror});
  for (EstimatorKind k : {EstimatorKind::local, EstimatorKind::complete}) {
    double one = 0;
    for (int t : {1, 2}) {
      const Measured m = measure(f, k, seconds, t);
      if (t == 1) one = m.histories_per_second;
      fmt::print("{:<10} {:>8} {:>14.4g} {:>16.3g}\n", estimator_name(k), t, m.histories_per_second,
                 m.histories_per_second / one);
    }
  }
  return 0;
}
