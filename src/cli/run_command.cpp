#include "cli/run_command.h"

#include "cli/interrupt.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>

#include "cli/light_table.h"
#include "cli/mpi_job.h"
#include "cli/python_tool.h"
#include "cli/results_table.h"
#include "cli/run_options.h"
#include "cli/usage_error.h"
#include "io/exr_file.h"
#include "io/grid_csv.h"
#include "io/npy_file.h"
#include "io/output_file.h"
#include "io/results_csv.h"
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
  std::string checkpoint, resume;
  double checkpoint_every = 300;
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

// Each camera beside the JSON OUT.json: OUT_NAME.exr, and its pictures OUT_NAME_*.png drawn
// by tools/plot_camera.py from a temporary OUT_NAME.planes.npy, all staged; `plotted` false
// once a plot failed (no more are tried).
void write_camera_files(const RunResult& r, const std::string& stem, StagedFiles& staged,
                        bool& plotted) {
  for (std::size_t c = 0; c < r.cameras.size(); ++c) {
    const CameraResult& cam = r.cameras[c];
    const std::string base = fmt::format("{}_{}", stem, cam.name);
    write_camera_exr(staged.path_for(base + ".exr"), cam, staged.final_path(base + ".exr"));
    if (!plotted) continue;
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
    // Scratch, not an output: a hidden name the commit leaves out.
    const std::string npy = staged.path_for(".stokeslux-" + base + ".planes.npy");
    write_npy(npy, {8, static_cast<std::size_t>(cam.height), static_cast<std::size_t>(cam.width)},
              planes);
    plotted = run_python_tool("plot_camera.py", {npy, staged.path_for(base), cam.name});
    std::error_code ignored;
    std::filesystem::remove(npy, ignored);
  }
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

// --out OUT.json: the results (OUT.json, its table OUT.csv, OUT_GRID.csv per grid, OUT_CAMERA.exr
// per camera) and the pictures of every grid and camera are staged, then published together
// (io/output_file.h): an error or a signal leaves none of them. A plot that fails keeps the
// results without the pictures (exit 1: the tools can draw them from the tables later).
// Returns the command's status.
int write_output_files(const RunArgs& a, const SceneFile& file, const RunResult& result,
                       const InterruptGuard& interrupt,
                       const std::function<void(const std::string&)>& say) {
  namespace fs = std::filesystem;
  const std::string folder = fs::path(a.out).parent_path().string();
  const std::string stem = fs::path(a.out).stem().string();
  const std::string prefix = (fs::path(folder) / stem).string();
  interrupt.begin_writing();
  const auto dropped = [&] {
    fmt::print(stderr, "stokeslux: interrupted while writing: nothing written to {}\n",
               folder.empty() ? "." : folder);
    return interrupt.exit_status();
  };
  try {
    StagedFiles staged(folder);
    staged.write(fs::path(a.out).filename().string(),
                 [&](std::ostream& out) { write_results_json(out, file.scene, result, a.scene); });
    staged.write(stem + ".csv", results_csv(file.scene, result));
    for (std::size_t g = 0; g < file.scene.grids.size(); ++g)
      staged.write(fmt::format("{}_{}.csv", stem, file.scene.grids[g].name),
                   grid_csv(file.scene, result, g));
    // The results are these; what the plots add are pictures.
    std::vector<std::string> results = staged.names();
    for (const CameraResult& cam : result.cameras)
      results.push_back(fmt::format("{}_{}.exr", stem, cam.name));
    bool plotted = true;
    write_camera_files(result, stem, staged, plotted);
    if (plotted && !file.scene.grids.empty()) {
      std::vector<std::string> args = {"--into", staged.folder()};
      if (a.no_smooth) args.push_back("--no-smooth");
      for (const DetectorGrid& g : file.scene.grids)
        args.push_back(staged.path_for(fmt::format("{}_{}.csv", stem, g.name)));
      plotted = run_python_tool("plot_grid.py", args);
    }
    if (interrupt.interrupted_while_writing()) return dropped();
    if (plotted)
      staged.commit();
    else
      staged.commit(results);
    say(fmt::format("results written to {} and {}.csv\n", a.out, prefix));
    if (!file.scene.grids.empty()) say(fmt::format("grid tables written to {}_*.csv\n", prefix));
    for (const CameraResult& cam : result.cameras)
      say(fmt::format("camera {} written to {}_{}.exr\n", cam.name, prefix, cam.name));
    if (!plotted) {
      fmt::print(stderr, "stokeslux: the results are written, without the pictures\n");
      return 1;
    }
  } catch (const OutputError& e) {
    if (interrupt.interrupted_while_writing()) return dropped();
    throw UsageError(e.what());
  }
  if (!file.scene.grids.empty()) say(fmt::format("grid pictures written to {}_*.png\n", prefix));
  for (const CameraResult& cam : result.cameras)
    say(fmt::format("camera {}'s pictures written to {}_{}_*.png\n", cam.name, prefix, cam.name));
  return 0;
}

int run(const RunArgs& a) {
  Team& team = job_team();
  std::vector<std::string> columns;
  std::optional<SceneFile> loaded;
  RunSettings settings;
  CheckpointIdentity identity;
  // --resume FILE goes on writing FILE unless --checkpoint names another.
  const std::string checkpoint_path = a.checkpoint.empty() ? a.resume : a.checkpoint;
  std::optional<RunState> resumed;
  ByteWriter resumed_bytes;
  // Every rank loads the scene; the root alone checks what it will write and reads the
  // checkpoint. An error on any rank ends them all here (cli/mpi_job.h).
  agree_on([&] {
    columns = parse_columns(a.columns);
    loaded = load_scene_or_usage_error(a.scene, a.options.overrides());
    std::vector<std::string> inputs = loaded->inputs;
    inputs.push_back(a.scene);
    if (!a.out.empty() && std::filesystem::path(a.out).extension() == ".csv")
      throw UsageError(fmt::format(
          "--out {}: give the JSON's name (FILE.json): the table FILE.csv is written beside it",
          a.out));
    if (team.root() && !a.out.empty()) {
      // The checkpoint resumed from is an input of the results too (it goes on being
      // rewritten as the checkpoint, which is its own business).
      std::vector<std::string> read = inputs;
      if (!a.resume.empty()) read.push_back(a.resume);
      check_output_folder(a.out, read);
      check_output_names(std::filesystem::absolute(a.out).parent_path().string(), read,
                         run_output_names(a.out, loaded->scene));
    }
    if (team.root() && !checkpoint_path.empty()) {
      if (!a.out.empty() &&
          std::filesystem::absolute(a.out) == std::filesystem::absolute(checkpoint_path))
        throw UsageError(fmt::format("--checkpoint {}: the same file as --out", checkpoint_path));
      check_output_folder(checkpoint_path, inputs);
    }
    settings = a.options.run_settings(loaded->settings);
    check_run_threads(settings, team);
    // auto picks by the pilots' measured times: a checkpoint, or one history replayed,
    // needs the estimator known before the run.
    if (settings.simulation.estimator_auto && (!checkpoint_path.empty() || a.replay >= 0))
      throw UsageError(fmt::format(
          "{}: simulation.estimator is auto, which picks the estimator from timed pilots; "
          "name one (complete, backward or local) for a run that {}",
          a.replay >= 0 ? "--replay-history" : (a.resume.empty() ? "--checkpoint" : "--resume"),
          a.replay >= 0 ? "replays a history" : "checkpoints"));
    // It reads every input file again: only for a run that checkpoints.
    if (!checkpoint_path.empty())
      identity = checkpoint_identity(*loaded, a.options.overrides(), settings.simulation);
    if (team.root() && !a.resume.empty()) {
      resumed.emplace(run_layout(settings.simulation), run_bins(loaded->scene));
      try {
        read_checkpoint(a.resume, identity, *resumed);
      } catch (const CheckpointError& e) {
        throw UsageError(fmt::format("--resume {}", e.what()));
      }
      resumed->write(resumed_bytes);
    }
  });
  const SceneFile& file = *loaded;
  if (team.size() > 1) {
    RankFields fields =
        rank_fields(checkpoint_path.empty()
                        ? checkpoint_identity(file, a.options.overrides(), settings.simulation)
                        : identity,
                    settings.simulation);
    // Steps only some ranks would take wait for the others forever.
    fields.emplace_back("--resume", a.resume.empty() ? "not given" : "given");
    fields.emplace_back("--replay-history", std::to_string(a.replay));
    agree_with_root(fields);
  }
  if (!a.resume.empty() && team.size() > 1) {
    // The root's checkpoint to every rank: they need not share a file system.
    team.broadcast(resumed_bytes.bytes());
    if (!team.root()) {
      resumed.emplace(run_layout(settings.simulation), run_bins(file.scene));
      ByteReader in(resumed_bytes.bytes());
      resumed->read(in);
    }
  }
  ProgressReporter progress;
  if (!a.quiet) settings.progress = [&](const Progress& p) { progress(p); };
  if (a.replay >= 0) return replay(a, file, settings);
  const InterruptGuard interrupt;
  settings.interrupt = interrupt.flag();
  settings.team = &team;
  if (resumed) settings.resume = &*resumed;
  // A resumed run never undoes histories: asking for fewer than the checkpoint holds gives
  // the checkpoint's, which is said (else a report of 4096 for --histories 1024 is a puzzle).
  if (resumed && team.root() && resumed->done > settings.simulation.max_histories())
    fmt::print(stderr,
               "stokeslux: warning: --resume {}: the checkpoint holds {} histories, more than "
               "the {} asked for; the results are those of its {}\n",
               a.resume, resumed->done, settings.simulation.max_histories(), resumed->done);
  std::uint64_t checkpointed = 0;  // histories in the last checkpoint written
  bool checkpoint_failed = false;
  if (!checkpoint_path.empty()) {
    settings.checkpoint_every = a.checkpoint_every;
    settings.checkpoint = [&](const RunState& s) {
      // A checkpoint that cannot be written (a full disk) costs the run nothing else.
      try {
        write_checkpoint(checkpoint_path, identity, s);
        checkpointed = s.done;
        checkpoint_failed = false;
      } catch (const OutputError& e) {
        if (!checkpoint_failed) {
          progress.finish();
          fmt::print(stderr, "stokeslux: warning: checkpoint not written: {}\n", e.what());
        }
        checkpoint_failed = true;
      }
    };
  }
  RunResult result;
  try {
    result = run_simulation(file.scene, settings);
  } catch (const NonFiniteScore& e) {
    progress.finish();
    if (team.root()) fmt::print(stderr, "stokeslux: error: {}\n", e.what());
    return 1;
  } catch (const RunInterrupted& e) {
    progress.finish();
    interrupt.agree_on_signal(team);
    if (team.root()) fmt::print(stderr, "stokeslux: {}: nothing written\n", e.what());
    return interrupt.exit_status();
  }
  // A signal to one rank stops them all (at a round's end): every rank exits as that one.
  interrupt.agree_on_signal(team);
  progress.finish();
  // --quiet: warnings and errors only (the results are in --out). The root alone speaks
  // and writes.
  const auto say = [&](const std::string& text) {
    if (!a.quiet && team.root()) fmt::print("{}", text);
  };
  say(light_table(file.scene));
  say(results_table(file.scene, result, columns));
  if (a.checks) say(checks_table(file.scene, result));
  if (team.root())
    for (const std::string& w : failed_checks(file.scene, result))
      fmt::print(stderr, "stokeslux: warning: {}\n", w);
  if (team.root() && !a.out.empty()) {
    const int written = write_output_files(a, file, result, interrupt, say);
    if (written != 0) return written;
  }
  if (team.root() && !checkpoint_path.empty() && !checkpoint_failed)
    say(fmt::format("checkpoint written to {} ({} histories)\n", checkpoint_path, checkpointed));
  if (result.stop_reason == StopReason::interrupted) {
    if (team.root())
      fmt::print(stderr, "stokeslux: interrupted after {} histories: the results so far{}{}\n",
                 result.histories, a.out.empty() ? " are above" : " are written",
                 checkpoint_path.empty() || checkpoint_failed
                     ? std::string()
                     : fmt::format("; go on with --resume {}", checkpoint_path));
    return interrupt.exit_status();
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene and print illuminance per detector");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("scene", args->scene, "scene file (YAML)")->required();
  cmd->add_option("--out", args->out,
                  "write the results JSON here, its table FILE.csv beside it, and the grids' and "
                  "cameras' files (default: none, the tables are printed only)");
  cmd->add_flag("--quiet,-q", args->quiet,
                "print only warnings and errors: no progress line, no tables (default: off)");
  cmd->add_option("--columns", args->columns,
                  "the table's columns, e.g. E_pol,E_scalar,rel_diff,R (or all; default: what "
                  "fits 120 characters)");
  cmd->add_flag(
      "--no-smooth", args->no_smooth,
      "grid pictures: one flat colour per point instead of interpolated shading (default: off)");
  cmd->add_flag("--checks", args->checks,
                "print the statistical checks of every detector: R, VOV, tail slope, trends "
                "(default: off; failed checks are warned about either way)");
  cmd->add_option_function<std::string>(
      "--replay-history",
      [args](const std::string& text) {
        args->replay = static_cast<std::int64_t>(
            parse_whole_number("--replay-history", text, 0, (std::uint64_t(1) << 53) - 1));
      },
      "trace only history I (of the run's seed) and print its path and scores (default: none)");
  cmd->add_option("--checkpoint", args->checkpoint,
                  "keep the run's state in this file (at round ends, every --checkpoint-every "
                  "seconds, and when it stops), to go on from with --resume (default: none)");
  cmd->add_option("--checkpoint-every", args->checkpoint_every,
                  "seconds between checkpoints (default: 300)")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--resume", args->resume,
                  "go on from this checkpoint (of the same scene, seed and version), and keep "
                  "writing it unless --checkpoint names another file (default: none)");
  args->options.add_to(*cmd);
  cmd->callback([args, &status] { status = run(*args); });
}

}  // namespace stokeslux
