#include "run/run_state.h"

#include <cmath>

namespace stokeslux {

void RunState::write_tallies(ByteWriter& out) const {
  total.write(out);
  out.put(counters);
  history.write(out);
  out.put(done);
}

void RunState::read_tallies(ByteReader& in) {
  total.read(in);
  counters = in.get<PathCounters>();
  history.read(in);
  done = in.get<std::uint64_t>();
}

void RunState::write(ByteWriter& out) const {
  write_tallies(out);
  out.put(round_start);
  out.put(round_chunks);
  out.put(round_merged);
  out.put(converged_at);
  out.put<std::uint8_t>(balanced);
  out.put_vector(balance);
  out.put(seconds);
  out.put(traced_seconds);
}

void RunState::read(ByteReader& in) {
  read_tallies(in);
  round_start = in.get<std::uint64_t>();
  round_chunks = in.get<std::uint64_t>();
  round_merged = in.get<std::uint64_t>();
  converged_at = in.get<std::uint64_t>();
  const auto b = in.get<std::uint8_t>();
  if (b > 1) throw BadBytes("the balance flag is neither true nor false");
  balanced = b == 1;
  balance = in.get_vector<double>(total.bins());
  for (double x : balance)
    if (!std::isfinite(x) || x < 0) throw BadBytes("a balance is not a finite share");
  seconds = in.get<double>();
  traced_seconds = in.get<double>();
  if ((round_chunks > 0 ? round_merged >= round_chunks : round_merged != 0) ||
      merged_chunks() < round_start || merged_chunks() > (std::uint64_t(1) << 53) ||
      done > merged_chunks() * kHistoriesPerChunk || converged_at > done || !(seconds >= 0) ||
      !(traced_seconds >= 0) || !std::isfinite(seconds + traced_seconds) || in.left() != 0)
    throw BadBytes("the run's position does not fit together");
}

}  // namespace stokeslux
