#include "cli/run_options.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "cli/usage_error.h"
#include "core/hash.h"
#include "io/output_file.h"
#include "io/yaml_reader.h"
#include "run/thread_start.h"

namespace stokeslux {

std::uint64_t parse_whole_number(const std::string& option, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi) {
  const auto fail = [&] {
    const auto bound = [](std::uint64_t v) {
      return v == (std::uint64_t(1) << 53) ? std::string("2^53") : std::to_string(v);
    };
    return CLI::ValidationError(
        option,
        fmt::format("must be a whole number from {} to {}, got '{}'", bound(lo), bound(hi), text));
  };
  const char* end = text.data() + text.size();
  std::uint64_t n = 0;
  if (auto [p, ec] = std::from_chars(text.data(), end, n); ec == std::errc() && p == end) {
    if (n < lo || n > hi) throw fail();
    return n;
  }
  // 1e6 as in the scene file; anything else that is not a whole number in range is refused
  // (an unsigned parse would take -1 as 2^64 - 1).
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end || !(v >= static_cast<double>(lo)) ||
      !(v <= static_cast<double>(hi)) || v != std::floor(v))
    throw fail();
  return static_cast<std::uint64_t>(v);
}

void RunOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--set", sets,
                 "override a scene key, e.g. materials.wall.specular_fraction=0.6 (repeatable; "
                 "default: none)")
      ->take_all();
  cmd.add_option_function<std::string>(
      "--histories",
      [this](const std::string& text) {
        histories = parse_whole_number("--histories", text, 1, std::uint64_t(1) << 53);
      },
      "number of histories, 1 to 2^53 (default: the scene's simulation.histories)");
  cmd.add_option_function<std::string>(
      "--seed",
      [this](const std::string& text) {
        seed = parse_whole_number("--seed", text, 0, std::uint64_t(1) << 53);
        seed_given = true;
      },
      "random seed, 0 to 2^53 (default: the scene's simulation.seed)");
  cmd.add_option("--threads", threads, "worker threads (default: every core)")
      ->check(CLI::Range(1, 4096));
}

std::vector<Override> RunOptions::overrides() const {
  std::vector<Override> out;
  try {
    for (const std::string& s : sets)
      out.push_back(parse_override(s));
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return out;
}

void RunOptions::apply(SimulationSettings& s) const {
  if (histories) {
    s.histories = histories;
    s.histories_given = true;
  }
  if (seed_given) s.seed = seed;
}

RunSettings RunOptions::run_settings(const SimulationSettings& s) const {
  RunSettings r;
  r.simulation = s;
  apply(r.simulation);
  r.threads = threads;
  return r;
}

CheckpointIdentity checkpoint_identity(const SceneFile& file, const std::vector<Override>& o,
                                       const SimulationSettings& s) {
  Fnv1a h;
  const auto add_file = [&](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError(fmt::format("{}: cannot read", path));
    std::vector<char> buffer(1 << 16);
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0)
      h.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
    h.add("\0", 1);
  };
  add_file(file.path);
  for (const std::string& input : file.inputs)
    add_file(input);
  const std::vector<std::string> stopping = {
      "simulation.histories",        "simulation.target_rel_error", "simulation.target_quantity",
      "simulation.target_detectors", "simulation.time_limit",       "simulation.seed"};
  for (const Override& x : o)
    if (std::find(stopping.begin(), stopping.end(), x.key) == stopping.end())
      h.add(x.key).add("=", 1).add(x.value).add("\0", 1);
  return {program_version(), h.value(), s.seed, s.estimator_label()};
}

std::vector<std::pair<std::string, std::string>> rank_fields(const CheckpointIdentity& id,
                                                             const SimulationSettings& s) {
  std::string targets;
  for (const std::string& t : s.target_detectors)
    targets += (targets.empty() ? "" : ",") + t;
  return {{"the program's version", id.version},
          {"the scene (its files and --set options)", fmt::format("{:016x}", id.scene)},
          {"the seed", std::to_string(s.seed)},
          {"the estimator", s.estimator_label()},
          {"the histories", std::to_string(s.max_histories())},
          {"the target relative error", fmt::format("{}", s.target_rel_error)},
          {"the target quantity", target_quantity_name(s.target_quantity)},
          {"the target detectors", targets.empty() ? "all" : targets},
          {"the time limit", fmt::format("{} s", s.time_limit)}};
}

void check_run_threads(const RunSettings& settings, const Team& team) {
  try {
    check_threads_can_start(run_threads(settings, team));
  } catch (const ThreadsUnavailable& e) {
    throw UsageError(e.what());
  }
}

SceneFile load_scene_or_usage_error(const std::string& path, const std::vector<Override>& o) {
  try {
    SceneFile f = load_scene_file(path, o);
    for (const std::string& w : f.warnings)
      fmt::print(stderr, "stokeslux: warning: {}\n", w);
    return f;
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

void check_output_folder(const std::string& path, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::absolute(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw UsageError(
        fmt::format("{}: cannot write: folder {} does not exist", path, parent.string()));
  if (fs::is_directory(path, ec))
    throw UsageError(
        fmt::format("{}: cannot write: it is a folder (give a file name, e.g. "
                    "{}/results.json)",
                    path, path));
  check_output_names(fs::path(path).parent_path().string(), inputs,
                     {fs::path(path).filename().string()});
  // Writable: the results go to a temporary file in the folder, renamed at the end
  // (io/output_file.h); make one now (a new file of a random name) rather than find out
  // after the run.
  if (!folder_takes_new_files(parent.string()))
    throw UsageError(
        fmt::format("{}: cannot write: folder {} is not writable", path, parent.string()));
}

void check_output_names(const std::string& folder, const std::vector<std::string>& inputs,
                        const std::vector<std::string>& names) {
  namespace fs = std::filesystem;
  const fs::path dir = folder.empty() ? fs::path(".") : fs::path(folder);
  errno = 0;
  const long most = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  for (const std::string& n : names) {
    std::error_code ec;
    const fs::path out = fs::path(folder) / n;
    // Every name fits the folder's file system (the temporary names are short).
    if (most > 0 && static_cast<long>(n.size()) > most)
      throw UsageError(fmt::format(
          "{}: cannot write: its name has {} characters, more than the {} its folder allows",
          shortened(out.string()), n.size(), most));
    if (fs::is_directory(fs::symlink_status(out, ec)))
      throw UsageError(fmt::format("{}: cannot write: it is a folder", out.string()));
    for (const std::string& in : inputs)
      if (fs::exists(out, ec) && fs::equivalent(out, in, ec))
        throw UsageError(fmt::format("{}: cannot write the results over an input of the run ({})",
                                     out.string(), in));
  }
}

std::vector<std::string> run_output_names(const std::string& out, const Scene& scene) {
  const std::string stem = std::filesystem::path(out).stem().string();
  std::vector<std::string> names = {stem + ".csv"};
  for (const DetectorGrid& g : scene.grids)
    for (const char* tail : {".csv", "_E_pol.png", "_E_scalar.png", "_rel_diff.png"})
      names.push_back(fmt::format("{}_{}{}", stem, g.name, tail));
  for (const Camera& c : scene.cameras)
    for (const char* tail :
         {".exr", "_luminance.png", "_tonemapped.png", "_dolp.png", "_aolp.png", "_rel_diff.png"})
      names.push_back(fmt::format("{}_{}{}", stem, c.name, tail));
  return names;
}

}  // namespace stokeslux
