#include "cli/sweep_command.h"

#include "cli/interrupt.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <optional>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "cli/mpi_job.h"
#include "cli/python_tool.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/output_file.h"
#include "io/sweep_output.h"
#include "run/progress_reporter.h"
#include "run/runner.h"

namespace stokeslux {

namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string scene;
  std::string param;
  std::string out;
  RunOptions options;
};

// The values of KEY=...: a YAML list [V1, V2, ...] (whose items may be lists or maps
// themselves: [[0, 0, 2], [0, 0, 3]]), or V1;V2;... when values hold commas, or V1,V2,...
std::vector<std::string> split_values(const std::string& text, const std::string& all) {
  std::vector<std::string> values;
  const auto trim = [](std::string v) {
    const auto a = v.find_first_not_of(" \t"), b = v.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : v.substr(a, b - a + 1);
  };
  const std::string v = trim(all);
  // V1;V2 first: its values may themselves be lists ("[0,0,2];[0,0,3]").
  if (!v.empty() && v.front() == '[' && v.find(';') == std::string::npos) {
    if (v.back() != ']')
      throw UsageError(fmt::format("--param {}: a list of values must end with ']'", text));
    // Items at the top level of the outer brackets; brackets, braces and quotes nest.
    int depth = 0;
    char quote = 0;
    std::string item;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      const char c = v[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[' || c == '{') {
        ++depth;
      } else if (c == ']' || c == '}') {
        if (--depth < 0) throw UsageError(fmt::format("--param {}: unbalanced ']'", text));
      } else if (c == ',' && depth == 0) {
        values.push_back(trim(item));
        item.clear();
        continue;
      }
      item += c;
    }
    if (depth != 0 || quote) throw UsageError(fmt::format("--param {}: unbalanced list", text));
    values.push_back(trim(item));
  } else {
    const char sep = v.find(';') != std::string::npos ? ';' : ',';
    for (std::size_t start = 0;;) {
      const auto at = v.find(sep, start);
      values.push_back(trim(v.substr(start, at == std::string::npos ? at : at - start)));
      if (at == std::string::npos) break;
      start = at + 1;
    }
  }
  for (const std::string& x : values)
    if (x.empty()) throw UsageError(fmt::format("--param {}: empty value", text));
  return values;
}

Override parse_param(const std::string& text, std::vector<std::string>& values) {
  Override key;
  try {
    key = parse_override(text);
  } catch (const InputError&) {
    throw UsageError(fmt::format("--param {}: expected KEY=V1,V2,...", text));
  }
  values = split_values(text, key.value);
  return key;
}

// The sweep's folder (made at the end if missing) can be written: checked before the first
// value runs, not after the last.
void check_sweep_folder(const std::string& out_dir) {
  std::error_code ec;
  fs::path at = fs::absolute(out_dir, ec);
  while (!at.empty() && !fs::exists(at, ec) && at != at.parent_path())
    at = at.parent_path();
  if (!fs::is_directory(at, ec))
    throw UsageError(fmt::format("--out {}: {} is not a folder", out_dir, at.string()));
  if (!folder_takes_new_files(at.string()))
    throw UsageError(
        fmt::format("--out {}: cannot write: folder {} is not writable", out_dir, at.string()));
}

int sweep(const SweepArgs& a) {
  Team& team = job_team();
  std::vector<std::string> values;
  Override param;
  const std::string out_dir =
      a.out.empty() ? (fs::path("results") / fs::path(a.scene).stem()).string() : a.out;
  // Each value is loaded and checked up front (on every core), but only the first value's
  // scene is kept (its tables are the sweep's): the others are loaded again, one at a
  // time, when they run, so that memory does not grow with the values.
  std::optional<SceneFile> first;
  std::vector<std::vector<Override>> overrides;  // per value
  std::vector<SimulationSettings> settings_of;   // per value
  // Every value is checked before anything runs (on every rank: cli/mpi_job.h).
  agree_on([&] {
    param = parse_param(a.param, values);
    const std::vector<Override> base = a.options.overrides();
    if (team.root() && fs::exists(out_dir) && !fs::is_directory(out_dir))
      throw UsageError(fmt::format("--out {}: exists and is not a folder", out_dir));
    const std::size_t n = values.size();
    for (const std::string& v : values) {
      overrides.push_back(base);
      overrides.back().push_back({param.key, v, "--param"});
    }
    settings_of.resize(n);
    std::vector<std::vector<std::string>> warned(n);
    try {
      first = load_scene_file(a.scene, overrides[0]);
    } catch (const InputError& e) {
      throw UsageError(e.what());
    }
    settings_of[0] = first->settings;
    warned[0] = first->warnings;
    // The other values on every core (each load is independent); the error reported is the
    // first value's that fails, whatever the order they finish in.
    std::vector<std::string> errors(n);
    std::atomic<std::size_t> next{1}, failed{n};
    const auto check_values = [&] {
      for (std::size_t i; (i = next++) < n && i < failed.load();) {
        try {
          const SceneFile f = load_scene_file(a.scene, overrides[i]);
          settings_of[i] = f.settings;
          warned[i] = f.warnings;
        } catch (const InputError& e) {
          errors[i] = e.what();
          for (std::size_t at = failed.load(); i < at && !failed.compare_exchange_weak(at, i);) {
          }
        }
      }
    };
    std::vector<std::thread> helpers;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::min<std::size_t>(
        n - 1, a.options.threads > 0 ? static_cast<std::size_t>(a.options.threads) : cores);
    try {
      for (std::size_t w = 1; w < workers; ++w)
        helpers.emplace_back(check_values);
    } catch (const std::system_error&) {
      // Fewer helpers: the values are checked all the same.
    }
    check_values();
    for (std::thread& t : helpers)
      t.join();
    if (failed.load() < n) throw UsageError(errors[failed.load()]);
    // A warning is said once, with how many of the values it concerns.
    std::vector<std::pair<std::string, std::size_t>> warnings;
    for (const std::vector<std::string>& ws : warned)
      for (const std::string& w : ws) {
        auto it = std::find_if(warnings.begin(), warnings.end(),
                               [&](const auto& x) { return x.first == w; });
        if (it == warnings.end())
          warnings.emplace_back(w, 1);
        else
          ++it->second;
      }
    for (const auto& [w, n] : warnings)
      fmt::print(stderr, "stokeslux: warning: {}{}\n", w,
                 values.size() > 1 && n < values.size()
                     ? fmt::format(" ({} of the {} values)", n, values.size())
                     : "");
    // The sweep's files may not overwrite the scene or a file it reads.
    std::vector<std::string> inputs = first->inputs;
    inputs.push_back(a.scene);
    check_run_threads(a.options.run_settings(first->settings), team);
    if (team.root()) {
      check_output_names(out_dir, inputs,
                         {"table.md", "sweep.csv", "sweep.json", "sweep.png", "models.png"});
      check_sweep_folder(out_dir);
    }
  });

  if (team.size() > 1) {
    const SimulationSettings s = a.options.run_settings(first->settings).simulation;
    RankFields fields = rank_fields(checkpoint_identity(*first, overrides.front(), s), s);
    std::string all;
    for (const std::string& v : values)
      all += (all.empty() ? "" : ";") + v;
    fields.emplace_back("--param", param.key + "=" + all);
    agree_with_root(fields);
  }

  Sweep result{a.scene, param.key, {}};
  // A signal stops the value running at its next chunk; the values done so far (that one
  // included, marked interrupted) are written, the rest are not run.
  const InterruptGuard interrupt;
  for (std::size_t i = 0; i < values.size(); ++i) {
    RunSettings settings = a.options.run_settings(settings_of[i]);
    settings.interrupt = interrupt.flag();
    settings.team = &team;
    ProgressReporter progress(
        fmt::format("[{} = {}, {}/{}] ", param.key, values[i], i + 1, values.size()));
    settings.progress = [&](const Progress& p) { progress(p); };
    // Checked above; read again (a file changed since is an error like any other).
    std::optional<SceneFile> again;
    if (i > 0) {
      try {
        again = load_scene_file(a.scene, overrides[i]);
      } catch (const InputError& e) {
        progress.finish();
        throw UsageError(e.what());
      }
    }
    const Scene& scene = i == 0 ? first->scene : again->scene;
    try {
      result.points.push_back({values[i], run_simulation(scene, settings)});
    } catch (const RunInterrupted&) {
      progress.finish();
      break;
    }
    progress.finish();
    if (result.points.back().result.stop_reason == StopReason::interrupted) break;
  }
  // A signal to one rank stops them all: every rank exits as that one. The root alone
  // writes.
  interrupt.agree_on_signal(team);
  if (!team.root()) return interrupt.signal() != 0 ? interrupt.exit_status() : 0;
  if (interrupt.signal() != 0 && result.points.empty()) {
    fmt::print(stderr, "stokeslux: interrupted before any history was done: nothing written\n");
    return interrupt.exit_status();
  }

  const Scene& scene = first->scene;
  const std::string table = sweep_markdown(scene, result);
  fmt::print("{}", table);
  // The tables and the pictures are staged and published together (io/output_file.h); a
  // plot that fails (its tool's error is on stderr) keeps the tables.
  interrupt.begin_writing();
  const bool models = first->settings.transport.reweighted;
  bool plotted = true;
  try {
    fs::create_directories(out_dir);
    StagedFiles staged(out_dir);
    staged.write("table.md", table);
    staged.write("sweep.csv", sweep_csv(scene, result));
    staged.write("sweep.json", sweep_json(scene, result));
    const std::vector<std::string> tables = staged.names();
    const std::string csv = staged.path_for("sweep.csv");
    plotted = run_python_tool("plot_sweep.py", {csv, staged.path_for("sweep.png")});
    // Three surface models on the same paths: their own picture.
    if (plotted && models)
      plotted = run_python_tool("plot_models.py", {csv, staged.path_for("models.png")});
    if (interrupt.interrupted_while_writing()) {
      fmt::print(stderr, "stokeslux: interrupted while writing: nothing written to {}\n", out_dir);
      return interrupt.exit_status();
    }
    if (plotted)
      staged.commit();
    else
      staged.commit(tables);
  } catch (const OutputError& e) {
    throw UsageError(e.what());
  } catch (const fs::filesystem_error& e) {
    throw UsageError(fmt::format("--out {}: {}", out_dir, e.what()));
  }
  if (!plotted) {
    fmt::print(stderr, "stokeslux: table.md, sweep.csv and sweep.json are written to {}\n",
               out_dir);
    return 1;
  }
  if (models)
    fmt::print("models.png (polarized Fresnel, scalar Fresnel, mirror) written to {}\n", out_dir);
  fmt::print("table.md, sweep.csv, sweep.json and sweep.png written to {}\n", out_dir);
  if (interrupt.signal() != 0) {
    fmt::print(stderr, "stokeslux: interrupted: {} of {} values written\n", result.points.size(),
               values.size());
    return interrupt.exit_status();
  }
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
  cmd->add_option("--out", args->out, "output folder (default: results/SCENE_NAME)");
  args->options.add_to(*cmd);
  cmd->callback([args, &status] { status = sweep(*args); });
}

}  // namespace stokeslux
