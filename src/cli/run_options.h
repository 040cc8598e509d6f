#pragma once
// Options shared by the commands that run simulations (run, sweep): --set, --histories,
// --seed, --threads.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/scene_file.h"
#include "run/checkpoint.h"
#include "run/runner.h"

namespace stokeslux {

struct RunOptions {
  std::vector<std::string> sets;
  std::uint64_t histories = 0;  // 0: from the scene file
  std::uint64_t seed = 0;
  bool seed_given = false;
  int threads = 0;

  void add_to(CLI::App& cmd);
  // The --set options parsed (UsageError on a malformed one).
  std::vector<Override> overrides() const;
  // Applies --histories and --seed to the scene file's settings.
  void apply(SimulationSettings& s) const;
  RunSettings run_settings(const SimulationSettings& s) const;
};

// The text of a whole-number option (digits, or 1e6 notation) in [lo, hi]; else
// CLI::ValidationError naming the option and the text as given.
std::uint64_t parse_whole_number(const std::string& option, const std::string& text,
                                 std::uint64_t lo, std::uint64_t hi);

// What a checkpoint of this run must match (run/checkpoint.h): the program's version, a
// fingerprint of the scene file's bytes, of each file it reads and of the --set options
// (but those of the stopping rules, simulation.histories, target_*, time_limit and seed,
// which a resumed run may change: the seed is compared by itself), the seed and the
// estimator.
CheckpointIdentity checkpoint_identity(const SceneFile& file, const std::vector<Override>& o,
                                       const SimulationSettings& s);

// What every rank of an MPI job must agree on (cli/mpi_job.h's agree_with_root): the
// program, the scene's fingerprint (its files and --set options), the seed, the estimator,
// the histories and the stopping rules.
std::vector<std::pair<std::string, std::string>> rank_fields(const CheckpointIdentity& id,
                                                             const SimulationSettings& s);

// UsageError unless the run's threads (run_threads) can start on this machine
// (run/thread_start.h): checked while the ranks still agree on errors, before the run.
void check_run_threads(const RunSettings& settings, const Team& team);

// Loads the scene with the overrides, turning input errors into UsageError.
SceneFile load_scene_or_usage_error(const std::string& path, const std::vector<Override>& o);

// Fails with UsageError unless `path` can be written (its folder exists and is writable,
// it is not a folder, it is none of `inputs`), so that a long run does not end in an
// unwritable output or overwrite its own scene.
void check_output_folder(const std::string& path, const std::vector<std::string>& inputs = {});
// Refuses (UsageError), before the run, outputs that could not be published or would
// overwrite an input (check_output_folder does it for its file): `names` are the files it
// writes into `folder`, each refused if longer than the folder's file system allows or a
// folder, and compared with every input by file identity (device and inode, links
// resolved), so a scene, mesh or photometric file under any of those names, or a link to
// one, is named in the error.
void check_output_names(const std::string& folder, const std::vector<std::string>& inputs,
                        const std::vector<std::string>& names);
// The names `run --out FOLDER/STEM.json` writes into FOLDER beside the JSON (which
// check_output_folder checks): STEM.csv, per grid STEM_GRID.csv and its three pictures, per
// camera STEM_CAMERA.exr and its five pictures.
std::vector<std::string> run_output_names(const std::string& out, const Scene& scene);

}  // namespace stokeslux
