#pragma once
// Checkpoint files (--checkpoint, --resume): a run's state (run_state.h) behind a header
// that names what it belongs to. Written atomically: a temporary file beside it, synced,
// renamed over it, the folder synced, so a kill at any moment leaves the last whole
// checkpoint. Read back only by the same version of stokeslux, for the same scene and
// seed: anything else is refused with CheckpointError saying which differs.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "run/run_state.h"

namespace stokeslux {

// What a checkpoint must match.
struct CheckpointIdentity {
  std::string version;      // the program's
  std::uint64_t scene = 0;  // fingerprint of the scene file, the files it reads, the --set options
  std::uint64_t seed = 0;
  std::string estimator;
};

// The version written into checkpoints and compared on reading them.
std::string program_version();

// A checkpoint that cannot be resumed; what() names the file and the reason.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// OutputError (io/output_file.h) where it cannot be written.
void write_checkpoint(const std::string& path, const CheckpointIdentity& id, const RunState& state);
// Into `state`, whose total and history are made for the run's layout.
void read_checkpoint(const std::string& path, const CheckpointIdentity& id, RunState& state);

}  // namespace stokeslux
