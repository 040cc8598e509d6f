#include "cli/run_command.h"

#include "cli/interrupt.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "cli/light_table.h"
#include "cli/python_tool.h"
#include "cli/results_table.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/exr_file.h"
#include "io/grid_csv.h"
#include "io/npy_file.h"
#include "io/output_file.h"
#include "io/results_json.h"
#include "run/progress_reporter.h"
#include "transport/path_log.h"

namespace stokeslux {

namespace {

struct RunArgs {
  std::string scene;
  std::string out;
  bool checks = false;
  bool no_smooth = false;
  bool quiet = false;
  std::string columns;
  std::int64_t replay = -1;
  RunOptions options;
};

// One history alone, with its scores per detector: for a history a run reported as
// non-finite (the message gives its index and seed).
int replay(const RunArgs& a, const SceneFile& file, const RunSettings& settings) {
  PathCounters counters;
  PathLog log;
  path_log() = &log;
  const HistoryScores h = replay_history(file.scene, settings.simulation,
                                         static_cast<std::uint64_t>(a.replay), counters);
  path_log() = nullptr;
  const Scene& scene = file.scene;
  for (const PathEvent& e : log.events) {
    std::string where =
        fmt::format("{:<32} at ({:.6g}, {:.6g}, {:.6g})", e.what, e.point.x, e.point.y, e.point.z);
    if (e.material >= 0 && e.material < static_cast<int>(scene.material_names.size()))
      where += fmt::format(", material {}", scene.material_names[e.material]);
    if (e.primitive >= 0) where += fmt::format(", surface {}", e.primitive);
    if (e.lobe >= 0) where += fmt::format(", lobe {}", e.lobe);
    if (e.weight_pol != 0 || e.weight_scalar != 0)
      where += fmt::format(", weight {:.6g} (scalar {:.6g})", e.weight_pol, e.weight_scalar);
    fmt::print("{}\n", where);
  }
  fmt::print("history {} of seed {} (estimator {}): {} collisions, {} shadow rays\n", a.replay,
             settings.simulation.seed, estimator_name(settings.simulation.estimator),
             counters.collisions, counters.shadow_rays);
  bool finite = true;
  for (std::size_t k = 0; k < h.pol.size(); ++k) {
    fmt::print("{}: E_pol {:.17g}, E_scalar {:.17g}, E_direct {:.17g}\n",
               file.scene.detectors[k].name, h.pol[k], h.scalar[k], h.direct[k]);
    finite = finite && std::isfinite(h.pol[k]) && std::isfinite(h.scalar[k]) &&
             std::isfinite(h.direct[k]);
  }
  return finite ? 0 : 1;
}

// Each camera beside the JSON OUT.json: OUT_NAME.exr (into `results`), and its pictures
// OUT_NAME_*.png (into `pictures`) drawn by tools/plot_camera.py from a temporary
// OUT_NAME.planes.npy. False if a plot failed.
bool write_camera_files(const RunResult& r, const std::string& stem, const StagedFiles& results,
                        const StagedFiles& pictures) {
  for (std::size_t c = 0; c < r.cameras.size(); ++c) {
    const CameraResult& cam = r.cameras[c];
    const std::string base = fmt::format("{}_{}", stem, cam.name);
    const std::size_t n = static_cast<std::size_t>(cam.width) * cam.height;
    // S0..S3, L_scalar, S0_err, dL, dL_err; NaN where not computed.
    std::vector<float> planes(8 * n, std::numeric_limits<float>::quiet_NaN());
    const auto put = [&](int plane, const std::vector<Estimate>& image, bool err) {
      for (std::size_t p = 0; p < image.size(); ++p)
        planes[plane * n + p] = static_cast<float>(err ? image[p].err : image[p].mean);
    };
    for (int i = 0; i < 4; ++i)
      put(i, cam.stokes[i], false);
    put(4, cam.scalar, false);
    put(5, cam.stokes[0], true);
    put(6, cam.diff, false);
    put(7, cam.diff, true);
    const std::string npy = pictures.path_for(base + ".planes.npy");
    write_camera_exr(results.path_for(base + ".exr"), cam);
    write_npy(npy, {8, static_cast<std::size_t>(cam.height), static_cast<std::size_t>(cam.width)},
              planes);
    const bool plotted =
        run_python_tool("plot_camera.py", {npy, pictures.path_for(base), cam.name});
    std::error_code ignored;
    std::filesystem::remove(npy, ignored);
    if (!plotted) return false;
  }
  return true;
}

// --columns KEY,KEY,... (or all), checked before the run.
std::vector<std::string> parse_columns(const std::string& text) {
  std::vector<std::string> keys;
  if (text.empty()) return keys;
  const std::vector<std::string> known = table_column_keys();
  std::stringstream in(text);
  for (std::string key; std::getline(in, key, ',');) {
    if (key == "all" && text == "all") return {"all"};
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string list;
      for (const std::string& k : known)
        list += (list.empty() ? "" : ", ") + k;
      throw UsageError(
          fmt::format("--columns: no column '{}' (the columns: {}, or all)", key, list));
    }
    keys.push_back(key);
  }
  return keys;
}

// --out OUT.json: the results (OUT.json, OUT_GRID.csv per grid, OUT_CAMERA.exr per
// camera) appear together or not at all, then the pictures of every grid and camera, also
// together or not at all (a plot that fails keeps the results: exit 1). False if a plot
// failed.
bool write_output_files(const RunArgs& a, const SceneFile& file, const RunResult& result,
                        const std::function<void(const std::string&)>& say) {
  namespace fs = std::filesystem;
  const std::string folder = fs::path(a.out).parent_path().string();
  const std::string stem = fs::path(a.out).stem().string();
  const std::string prefix = (fs::path(folder) / stem).string();
  try {
    {
      StagedFiles results(folder);
      write_file_atomically(
          results.path_for(fs::path(a.out).filename().string()),
          [&](std::ostream& out) { write_results_json(out, file.scene, result, a.scene); });
      for (std::size_t g = 0; g < file.scene.grids.size(); ++g)
        write_file_atomically(
            results.path_for(fmt::format("{}_{}.csv", stem, file.scene.grids[g].name)),
            grid_csv(file.scene, result, g));
      StagedFiles pictures(folder);
      // The EXRs are results; the planes the camera plots read are scratch in `pictures`.
      const bool cameras_plotted = write_camera_files(result, stem, results, pictures);
      results.commit();
      say(fmt::format("results written to {}\n", a.out));
      if (!file.scene.grids.empty()) say(fmt::format("grid tables written to {}_*.csv\n", prefix));
      for (const CameraResult& cam : result.cameras)
        say(fmt::format("camera {} written to {}_{}.exr\n", cam.name, prefix, cam.name));
      if (!cameras_plotted) return false;
      if (!file.scene.grids.empty()) {
        std::vector<std::string> args = {"--into", pictures.folder()};
        if (a.no_smooth) args.push_back("--no-smooth");
        for (const DetectorGrid& g : file.scene.grids)
          args.push_back(fmt::format("{}_{}.csv", prefix, g.name));
        if (!run_python_tool("plot_grid.py", args)) return false;
      }
      pictures.commit();
    }
    if (!file.scene.grids.empty()) say(fmt::format("grid pictures written to {}_*.png\n", prefix));
    for (const CameraResult& cam : result.cameras)
      say(fmt::format("camera {}'s pictures written to {}_{}_*.png\n", cam.name, prefix, cam.name));
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  }
  return true;
}

int run(const RunArgs& a) {
  const std::vector<std::string> columns = parse_columns(a.columns);
  const SceneFile file = load_scene_or_usage_error(a.scene, a.options.overrides());
  if (!a.out.empty()) {
    std::vector<std::string> inputs = file.inputs;
    inputs.push_back(a.scene);
    check_output_folder(a.out, inputs);
  }
  RunSettings settings = a.options.run_settings(file.settings);
  ProgressReporter progress;
  if (!a.quiet) settings.progress = [&](const Progress& p) { progress(p); };
  if (a.replay >= 0) return replay(a, file, settings);
  const InterruptGuard interrupt;
  settings.interrupt = interrupt.flag();
  RunResult result;
  try {
    result = run_simulation(file.scene, settings);
  } catch (const NonFiniteScore& e) {
    progress.finish();
    fmt::print(stderr, "stokeslux: error: {}\n", e.what());
    return 1;
  } catch (const RunInterrupted& e) {
    progress.finish();
    fmt::print(stderr, "stokeslux: {}: nothing written\n", e.what());
    return interrupt.exit_status();
  }
  progress.finish();
  // --quiet: warnings and errors only (the results are in --out).
  const auto say = [&](const std::string& text) {
    if (!a.quiet) fmt::print("{}", text);
  };
  say(light_table(file.scene));
  say(results_table(file.scene, result, columns));
  if (a.checks) say(checks_table(file.scene, result));
  for (const std::string& w : failed_checks(file.scene, result))
    fmt::print(stderr, "stokeslux: warning: {}\n", w);
  if (!a.out.empty() && !write_output_files(a, file, result, say)) return 1;
  if (result.stop_reason == StopReason::interrupted) {
    fmt::print(stderr, "stokeslux: interrupted after {} histories: the results so far{}\n",
               result.histories, a.out.empty() ? " are above" : " are written");
    return interrupt.exit_status();
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene and print illuminance per detector");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("--out", args->out, "write the results JSON here");
  cmd->add_flag("--quiet,-q", args->quiet,
                "print only warnings and errors (no progress line, no tables)");
  cmd->add_option("--columns", args->columns,
                  "the table's columns, e.g. E_pol,E_scalar,rel_diff,R (or all; default: what "
                  "fits 120 characters)");
  cmd->add_flag("--no-smooth", args->no_smooth,
                "grid pictures: one flat colour per point instead of interpolated shading");
  cmd->add_flag("--checks", args->checks,
                "print the statistical checks of every detector (R, VOV, tail slope, trends)");
  cmd->add_option_function<std::string>(
      "--replay-history",
      [args](const std::string& text) {
        args->replay = static_cast<std::int64_t>(
            parse_whole_number("--replay-history", text, 0, (std::uint64_t(1) << 53) - 1));
      },
      "trace only history I (of the run's seed) and print its scores");
  args->options.add_to(*cmd);
  cmd->callback([args, &status] { status = run(*args); });
}

}  // namespace stokeslux
