#include "cli/run_command.h"

#include <fmt/format.h>

#include <filesystem>

#include "cli/python_tool.h"
#include "cli/results_table.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/output_file.h"
#include "io/results_json.h"
#include "run/progress_reporter.h"

namespace stokeslux {

namespace {

struct RunArgs {
  std::string scene;
  std::string out;
  RunOptions options;
};

int run(const RunArgs& a) {
  const SceneFile file = load_scene_or_usage_error(a.scene, a.options.overrides());
  if (!a.out.empty()) check_output_folder(a.out);
  RunSettings settings = a.options.run_settings(file.settings);
  ProgressReporter progress;
  settings.progress = [&](const Progress& p) { progress(p); };
  const RunResult result = run_simulation(file.scene, settings);
  progress.finish();
  fmt::print("{}", results_table(file.scene, result));
  if (!a.out.empty()) {
    try {
      write_file_atomically(a.out, results_to_json(file.scene, result, a.scene).dump(2) + "\n");
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
    fmt::print("results written to {}\n", a.out);
    if (!file.scene.grids.empty()) {
      // Pictures of each grid beside the JSON: OUT_GRID_E_pol.png and so on.
      const std::string prefix =
          (std::filesystem::path(a.out).parent_path() / std::filesystem::path(a.out).stem())
              .string();
      if (!run_python_tool("plot_grid.py", {a.out, prefix})) return 1;
      fmt::print("grid pictures written to {}_*.png\n", prefix);
    }
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene and print illuminance per detector");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("--out", args->out, "write the results JSON here");
  args->options.add_to(*cmd);
  cmd->callback([args, &status] { status = run(*args); });
}

}  // namespace stokeslux
