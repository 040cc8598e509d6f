#pragma once
// The merge of chunks of histories into the run's total, in chunk order, whatever thread
// or MPI rank traced them: the sums are then added in the same order by one process or
// many, and the results are bit-identical.
//
// A round's chunks are dealt to the ranks by index (chunk c to rank c mod ranks); within
// a rank, threads take its chunks in order and finish every chunk they take. A rank other
// than the root sends each chunk it finishes, in its order, to the root (and a marker for
// each it did not trace); the root merges its own and the received ones in chunk order,
// a thread of its own receiving the others' while its threads trace (the only thread of
// the root that calls MPI during a round).
// A chunk cut short (the time limit), not traced (a stop) or holding a non-finite score is
// the last the root looks at: the histories merged stay a prefix of the run's.
//
// Memory: a thread takes a buffer before it takes a chunk, from a pool of at most `limit`;
// a finished chunk waits in its buffer until the chunks before it are merged (or sent),
// and the lowest chunk not yet merged is always being traced by a thread that holds one,
// so the pool never deadlocks.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "results/checks.h"
#include "results/results.h"
#include "results/tally.h"
#include "run/team.h"

namespace stokeslux {

struct ChunkBuffer {
  enum class End : std::uint8_t { whole, cut, bad, not_traced };
  TallyArray tallies;
  PathCounters counters;
  std::uint64_t histories = 0;  // traced and scored (before a bad one)
  End end = End::whole;
  std::uint64_t bad_history = 0;  // End::bad: the history that scored a NaN or infinity
};

// The total, counters and error history just before a chunk cut short was merged: the
// chunk boundary a checkpoint can continue from exactly.
struct MergedPrefix {
  TallyArray total;
  PathCounters counters;
  ErrorHistory history;
  std::uint64_t histories = 0, round_chunks_merged = 0;
};

class ChunkMerger {
 public:
  // keep_prefix: keep a MergedPrefix when a chunk cut short is merged. remote_limit: the
  // root's buffers for chunks received ahead of the merge.
  ChunkMerger(const TallyLayout& layout, std::size_t bins, std::size_t limit, TallyArray& total,
              PathCounters& counters, ErrorHistory& history,
              std::chrono::steady_clock::time_point start, Team& team, bool keep_prefix,
              std::size_t remote_limit = 2);
  ~ChunkMerger();
  ChunkMerger(const ChunkMerger&) = delete;
  ChunkMerger& operator=(const ChunkMerger&) = delete;

  // A round of `chunks` chunks beginning at chunk `first` of the run, of which the first
  // `merged` are merged already (a resumed run).
  void start_round(std::uint64_t first, std::size_t chunks, std::size_t merged);
  // This rank's chunks of the round, in order: the round's indices first, first + step, ...
  std::size_t first_local() const { return first_local_; }
  std::size_t step() const { return static_cast<std::size_t>(team_.size()); }
  // A buffer to trace into, nullptr once this rank stops taking chunks.
  ChunkBuffer* acquire();
  void give_back(ChunkBuffer* b);
  // Chunk c of the round is done: merged (root) or sent (others) as soon as every chunk
  // before it is.
  void hand_in(std::size_t c, ChunkBuffer* b);
  // After the round's threads have ended: the root receives what it has not, the others
  // send a marker for each chunk they did not trace.
  void finish_round();
  // This rank takes no more chunks.
  void stop();

  // Root: histories merged since the run began (with a resumed run's), the round's
  // chunks merged, and the run's first non-finite history if one was seen.
  std::uint64_t merged() const { return merged_; }
  void set_merged(std::uint64_t n) { merged_ = n; }
  std::size_t round_merged() const { return round_merged_; }
  std::optional<std::uint64_t> bad_history() const;
  std::optional<MergedPrefix>& prefix() { return prefix_; }
  // The floor a chunk's kept scores need (TallyArray::set_tail_floor): the total's on
  // the root, the last one broadcast on the others.
  void set_tail_floor(TallyArray& t);
  void set_remote_floors(std::vector<double> floors) { floors_ = std::move(floors); }

 private:
  int owner(std::size_t c) const { return static_cast<int>(c % step()); }
  void advance(bool round_over);  // with m_ held
  void receive_round();           // the root's receiver thread
  void absorb(const ChunkBuffer& b);
  void send(const ChunkBuffer& b);
  void receive(int from, ChunkBuffer& into);

  const TallyLayout& layout_;
  std::size_t bins_, limit_, remote_limit_;
  TallyArray& total_;
  PathCounters& counters_;
  ErrorHistory& history_;
  std::chrono::steady_clock::time_point start_;
  Team& team_;
  bool keep_prefix_;
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::unique_ptr<ChunkBuffer>> owned_;
  std::vector<ChunkBuffer*> free_, ready_;
  // The root's buffers for received chunks.
  std::vector<std::unique_ptr<ChunkBuffer>> remote_owned_;
  std::vector<ChunkBuffer*> remote_free_;
  std::vector<std::uint8_t> message_;
  std::vector<double> floors_;
  std::uint64_t first_chunk_ = 0;
  std::atomic<std::uint64_t> merged_{0};  // read by the progress line's thread
  std::uint64_t bad_ = std::numeric_limits<std::uint64_t>::max();
  std::size_t next_ = 0, round_merged_ = 0, first_local_ = 0;
  bool stopping_ = false, cut_ = false, round_over_ = false;
  std::thread receiver_;
  std::optional<MergedPrefix> prefix_;
};

}  // namespace stokeslux
