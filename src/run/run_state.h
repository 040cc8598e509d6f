#pragma once
// Where a run stands between chunks: what a checkpoint holds, what the root broadcasts to
// the other MPI ranks (after the pilot round, so that every rank balances alike, and at
// the end, so that every rank reports alike), and what --resume starts from. Always at a
// chunk boundary: the histories merged are the chunks [0, merged_chunks()) of the run.

#include <cstdint>
#include <vector>

#include "core/bytes.h"
#include "results/checks.h"
#include "results/results.h"
#include "results/tally.h"

namespace stokeslux {

// Histories per chunk: the unit of the merge order, and of a state's position.
inline constexpr std::uint64_t kHistoriesPerChunk = 1024;

struct RunState {
  RunState() = default;
  // An empty state of the run's layout and bins.
  RunState(const TallyLayout& layout, std::size_t bins)
      : total(layout, bins), history(bins, layout.paired) {}

  TallyArray total;  // without the offsets (the estimator's exact part, not saved)
  PathCounters counters;
  ErrorHistory history;
  std::uint64_t done = 0;  // histories merged
  // The round in progress: its first chunk, its size (0: none begun; the next begins at
  // round_start, once the last round's stopping rules are looked at, again) and its chunks
  // merged.
  std::uint64_t round_start = 0, round_chunks = 0, round_merged = 0;
  std::uint64_t converged_at = 0;          // runner.cpp: when the scored targets met the target
  bool balanced = false;                   // the pilot's balance made (Estimator::balance)
  std::vector<double> balance;             // Estimator::balance_state
  double seconds = 0, traced_seconds = 0;  // of the run so far (every sitting)

  std::uint64_t merged_chunks() const { return round_start + round_merged; }
  // The tallies alone (total, counters, history, done), or everything.
  void write_tallies(ByteWriter& out) const;
  void read_tallies(ByteReader& in);
  void write(ByteWriter& out) const;
  // Into a state whose total and history were made for the run's layout (BadBytes where
  // the bytes are not such a state).
  void read(ByteReader& in);
};

}  // namespace stokeslux
