#include "cli/run_options.h"

#include <filesystem>

#include <fmt/format.h>

#include "cli/usage_error.h"

namespace stokeslux {

void RunOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--set", sets, "override a scene key, e.g. materials.wall.specular_fraction=0.6")
      ->take_all();
  cmd.add_option_function<std::uint64_t>(
      "--histories",
      [this](const std::uint64_t& n) {
        if (n < 1) throw CLI::ValidationError("--histories", "must be at least 1, got 0");
        if (n > (std::uint64_t(1) << 53))
          throw CLI::ValidationError("--histories", fmt::format("must be at most 2^53, got {}", n));
        histories = n;
      },
      "number of histories (overrides the scene file)");
  cmd.add_option_function<std::uint64_t>(
      "--seed",
      [this](const std::uint64_t& s) {
        seed = s;
        seed_given = true;
      },
      "random seed (overrides the scene file)");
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

void check_output_folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    throw UsageError(
        fmt::format("{}: cannot write: folder {} does not exist", path, parent.string()));
}

}  // namespace stokeslux
