// The MPI reduction on paper (not a test): what the root does per chunk of 1024 histories
// another rank sends it (read the message, merge it in chunk order) against what a rank
// does to make one (trace it), and what a checkpoint costs. The root keeps up with
//   N_max = t_trace / t_take
// ranks before it becomes the bottleneck, and receives N * bytes / t_trace per second.
//
//   bench_reduction [SCENE ...]   (default: the paper room, the classroom, the office)

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/scene_file.h"
#include "run/checkpoint.h"
#include "run/runner.h"
#include "transport/estimator_factory.h"

namespace {

using namespace stokeslux;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void measure(const std::string& path) {
  const SceneFile f = load_scene_file(path);
  const SimulationSettings& sim = f.settings;
  const auto estimator = make_estimator(sim.estimator, f.scene, sim.transport);
  const TallyLayout layout = run_layout(sim);
  const std::size_t bins = run_bins(f.scene);
  HistoryScores scratch = history_scores_for(f.scene);
  const LocalPart local = local_part(sim.estimator);

  // Tracing: a few chunks on one thread, after one to warm up.
  RunState state(layout, bins);
  TallyArray chunk(layout, bins);
  PathCounters counters;
  constexpr int kChunks = 4;
  trace_histories(*estimator, history_streams(sim), local, 0, 1024, scratch, chunk, counters,
                  f.scene.grids);
  state.total.merge(chunk);
  const auto t0 = Clock::now();
  for (int c = 1; c <= kChunks; ++c) {
    chunk.clear();
    chunk.set_tail_floor(state.total);
    trace_histories(*estimator, history_streams(sim), local, 1024 * c, 1024, scratch, chunk,
                    counters, f.scene.grids);
    state.total.merge(chunk);
  }
  const double t_trace = since(t0) / kChunks;

  // Taking a chunk: its message read back and merged, many times.
  ByteWriter message;
  chunk.write(message);
  TallyArray received(layout, bins);
  int takes = 0;
  const auto t1 = Clock::now();
  do {
    ByteReader in(message.bytes());
    received.read(in);
    state.total.merge(received);
    ++takes;
  } while (since(t1) < 0.5);
  const double t_take = since(t1) / takes;

  // A checkpoint of the run's state.
  state.done = 1024 * (kChunks + 1);
  const std::string ck = (std::filesystem::temp_directory_path() / "bench_reduction.ckpt").string();
  const auto t2 = Clock::now();
  write_checkpoint(ck, {"bench", 0, sim.seed, "x"}, state);
  const double t_ckpt = since(t2);
  const auto ck_bytes = std::filesystem::file_size(ck);
  std::filesystem::remove(ck);

  const double n_max = t_trace / t_take;
  fmt::print(
      "{}\n  {} bins x {} channels; a chunk: {:.1f} ms to trace (1 thread), "
      "{:.1f} kB to send, {:.1f} us for the root to take\n"
      "  the root keeps up with {:.0f} ranks (1 thread each); at 1000 ranks it receives "
      "{:.0f} MB/s and takes {:.0f} % of its time\n"
      "  a checkpoint: {:.1f} kB, {:.2f} ms to write (synced)\n",
      path, bins, layout.size(), 1e3 * t_trace, message.bytes().size() / 1e3, 1e6 * t_take, n_max,
      1000 * message.bytes().size() / t_trace / 1e6, 100 * 1000 / n_max, ck_bytes / 1e3,
      1e3 * t_ckpt);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenes(argv + 1, argv + argc);
  if (scenes.empty())
    for (const char* s : {"examples/paper_room.yaml", "examples/classroom/classroom.yaml",
                          "examples/office/office.yaml"})
      scenes.push_back(std::string(STOKESLUX_SOURCE_DIR) + "/" + s);
  for (const std::string& s : scenes)
    measure(s);
}
