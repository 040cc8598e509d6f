#include "cli/sweep_command.h"

#include <filesystem>

#include <fmt/format.h>

#include "cli/python_tool.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/output_file.h"
#include "io/sweep_output.h"
#include "run/progress_reporter.h"

namespace stokeslux {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string scene;
  std::string param;
  std::string out;
  RunOptions options;
};

Override parse_param(const std::string& text, std::vector<std::string>& values) {
  Override key;
  try {
    key = parse_override(text);
  } catch (const InputError&) {
    throw UsageError(fmt::format("--param {}: expected KEY=V1,V2,...", text));
  }
  for (std::size_t start = 0;;) {
    const auto comma = key.value.find(',', start);
    values.push_back(key.value.substr(start, comma == std::string::npos ? comma : comma - start));
    if (values.back().empty()) throw UsageError(fmt::format("--param {}: empty value", text));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return key;
}

int sweep(const SweepArgs& a) {
  std::vector<std::string> values;
  const Override param = parse_param(a.param, values);
  const std::vector<Override> base = a.options.overrides();
  const std::string out_dir =
      a.out.empty() ? (fs::path("results") / fs::path(a.scene).stem()).string() : a.out;
  if (fs::exists(out_dir) && !fs::is_directory(out_dir))
    throw UsageError(fmt::format("--out {}: exists and is not a folder", out_dir));

  // Every value is checked before anything runs.
  std::vector<SceneFile> files;
  for (const std::string& v : values) {
    std::vector<Override> o = base;
    o.push_back({param.key, v});
    files.push_back(load_scene_or_usage_error(a.scene, o));
  }

  Sweep result{a.scene, param.key, {}};
  for (std::size_t i = 0; i < files.size(); ++i) {
    RunSettings settings = a.options.run_settings(files[i].settings);
    ProgressReporter progress(
        fmt::format("[{} = {}, {}/{}] ", param.key, values[i], i + 1, values.size()));
    settings.progress = [&](const Progress& p) { progress(p); };
    result.points.push_back({values[i], run_simulation(files[i].scene, settings)});
    progress.finish();
  }

  const Scene& scene = files.front().scene;
  const std::string table = sweep_markdown(scene, result);
  fmt::print("{}", table);
  try {
    fs::create_directories(out_dir);
    write_file_atomically((fs::path(out_dir) / "table.md").string(), table);
    write_file_atomically((fs::path(out_dir) / "sweep.csv").string(), sweep_csv(scene, result));
    write_file_atomically((fs::path(out_dir) / "sweep.json").string(), sweep_json(scene, result));
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  } catch (const fs::filesystem_error& e) {
    throw UsageError(fmt::format("--out {}: {}", out_dir, e.what()));
  }
  if (!run_python_tool("plot_sweep.py", {(fs::path(out_dir) / "sweep.csv").string(),
                                         (fs::path(out_dir) / "sweep.png").string()}))
    return 1;
  if (files.front().settings.transport.reweighted) {
    // Three surface models on the same paths: their own picture.
    if (!run_python_tool("plot_models.py", {(fs::path(out_dir) / "sweep.csv").string(),
                                            (fs::path(out_dir) / "models.png").string()}))
      return 1;
    fmt::print("models.png (polarized Fresnel, scalar Fresnel, mirror) written to {}\n", out_dir);
  }
  fmt::print("table.md, sweep.csv, sweep.json and sweep.png written to {}\n", out_dir);
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scene for each value of one key; write a table, a CSV and a plot");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("--param", args->param,
                  "KEY=V1,V2,... e.g. materials.wall.specular_fraction=0,0.5,1")
      ->required();
  cmd->add_option("--out", args->out, "output folder (default results/SCENE_NAME)");
  args->options.add_to(*cmd);
  cmd->callback([args, &status] { status = sweep(*args); });
}

}  // namespace stokeslux
