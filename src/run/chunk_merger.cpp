#include "run/chunk_merger.h"

namespace stokeslux {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ChunkMerger::ChunkMerger(const TallyLayout& layout, std::size_t bins, std::size_t limit,
                         TallyArray& total, PathCounters& counters, ErrorHistory& history,
                         std::chrono::steady_clock::time_point start, Team& team, bool keep_prefix,
                         std::size_t remote_limit)
    : layout_(layout),
      bins_(bins),
      limit_(limit),
      remote_limit_(remote_limit),
      total_(total),
      counters_(counters),
      history_(history),
      start_(start),
      team_(team),
      keep_prefix_(keep_prefix) {}

ChunkMerger::~ChunkMerger() {
  if (receiver_.joinable()) receiver_.join();
}

void ChunkMerger::start_round(std::uint64_t first, std::size_t chunks, std::size_t merged) {
  {
    std::lock_guard lock(m_);
    first_chunk_ = first;
    ready_.assign(chunks, nullptr);
    next_ = round_merged_ = merged;
    round_over_ = false;
    const std::size_t n = step(), me = static_cast<std::size_t>(team_.rank());
    first_local_ = merged + (me + n - merged % n) % n;
  }
  // The root's receiver: the other ranks' chunks, in order, while its threads trace.
  if (team_.root() && team_.size() > 1 && chunks > merged)
    receiver_ = std::thread([this] { receive_round(); });
}

void ChunkMerger::receive_round() {
  for (std::size_t c = next_; c < ready_.size(); ++c) {
    const int o = owner(c);
    if (o == team_.rank()) continue;
    // Ahead of the merge, into buffers of its own (a received chunk waits there for the
    // chunks before it): the lowest chunk not merged, when it is another rank's, is always
    // received or the next to be, so the receiver never waits for a buffer it holds.
    ChunkBuffer* b = nullptr;
    {
      std::unique_lock lock(m_);
      cv_.wait(lock, [&] { return !remote_free_.empty() || remote_owned_.size() < remote_limit_; });
      if (remote_free_.empty()) {
        remote_owned_.push_back(
            std::make_unique<ChunkBuffer>(ChunkBuffer{TallyArray(layout_, bins_), {}}));
        b = remote_owned_.back().get();
      } else {
        b = remote_free_.back();
        remote_free_.pop_back();
      }
    }
    receive(o, *b);  // without the lock: the threads go on tracing and merging
    std::lock_guard lock(m_);
    ready_[c] = b;
    advance(false);
    cv_.notify_all();
  }
}

ChunkBuffer* ChunkMerger::acquire() {
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return stopping_ || !free_.empty() || owned_.size() < limit_; });
  if (stopping_) return nullptr;
  if (free_.empty()) {
    owned_.push_back(std::make_unique<ChunkBuffer>(ChunkBuffer{TallyArray(layout_, bins_), {}}));
    return owned_.back().get();
  }
  ChunkBuffer* b = free_.back();
  free_.pop_back();
  return b;
}

void ChunkMerger::give_back(ChunkBuffer* b) {
  std::lock_guard lock(m_);
  free_.push_back(b);
  cv_.notify_all();
}

void ChunkMerger::hand_in(std::size_t c, ChunkBuffer* b) {
  std::lock_guard lock(m_);
  ready_[c] = b;
  advance(false);
  cv_.notify_all();
}

void ChunkMerger::finish_round() {
  {
    std::lock_guard lock(m_);
    round_over_ = true;
    advance(true);
    cv_.notify_all();
  }
  if (receiver_.joinable()) receiver_.join();
}

void ChunkMerger::stop() {
  std::lock_guard lock(m_);
  stopping_ = true;
  cv_.notify_all();
}

void ChunkMerger::advance(bool round_over) {
  round_over = round_over || round_over_;
  const int me = team_.rank();
  for (; next_ < ready_.size(); ++next_) {
    const bool mine = owner(next_) == me;
    if (!mine && !team_.root()) continue;
    ChunkBuffer* b = ready_[next_];
    if (!b && !mine) return;        // not received yet
    if (!b && !round_over) return;  // still being traced
    if (!b) {
      // Not taken: the round's threads have ended.
      ChunkBuffer marker;
      marker.end = ChunkBuffer::End::not_traced;
      if (team_.root())
        absorb(marker);
      else
        send(marker);
      continue;
    }
    if (team_.root())
      absorb(*b);
    else
      send(*b);
    ready_[next_] = nullptr;
    (mine ? free_ : remote_free_).push_back(b);
  }
}

void ChunkMerger::absorb(const ChunkBuffer& b) {
  if (b.end == ChunkBuffer::End::bad) bad_ = std::min(bad_, b.bad_history);
  if (cut_) return;  // nothing merges after a cut, but its bad history still counts
  if (b.end == ChunkBuffer::End::bad || b.end == ChunkBuffer::End::not_traced) {
    cut_ = stopping_ = true;
    return;
  }
  if (b.end == ChunkBuffer::End::cut && keep_prefix_)
    prefix_ = MergedPrefix{total_, counters_, history_, merged_.load(), round_merged_};
  total_.merge(b.tallies);
  counters_.merge(b.counters);
  merged_ += b.histories;
  ++round_merged_;
  history_.chunk_merged(first_chunk_ + next_ + 1, merged_.load(), seconds_since(start_), total_);
  if (b.end == ChunkBuffer::End::cut) cut_ = stopping_ = true;
}

// A chunk's message: how it ended, its counts, then (unless not traced) its tallies.
void ChunkMerger::send(const ChunkBuffer& b) {
  ByteWriter out;
  out.put(b.end);
  out.put(b.histories);
  out.put(b.bad_history);
  out.put(b.counters);
  if (b.end != ChunkBuffer::End::not_traced) b.tallies.write(out);
  team_.send_to_root(out.bytes());
}

void ChunkMerger::receive(int from, ChunkBuffer& b) {
  team_.receive_from(from, message_);
  ByteReader in(message_);
  b.end = in.get<ChunkBuffer::End>();
  b.histories = in.get<std::uint64_t>();
  b.bad_history = in.get<std::uint64_t>();
  b.counters = in.get<PathCounters>();
  if (b.end != ChunkBuffer::End::not_traced) b.tallies.read(in);
}

std::optional<std::uint64_t> ChunkMerger::bad_history() const {
  if (bad_ == std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return bad_;
}

void ChunkMerger::set_tail_floor(TallyArray& t) {
  std::lock_guard lock(m_);
  if (team_.root())
    t.set_tail_floor(total_);
  else
    t.set_tail_floor(floors_);
}

}  // namespace stokeslux
