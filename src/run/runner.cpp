#include "run/runner.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "run/camera_render.h"
#include "transport/estimator_factory.h"

namespace stokeslux {

namespace {

constexpr std::uint64_t kChunk = 1024;         // histories per chunk
constexpr std::uint64_t kChunksPerRound = 64;  // chunks between progress reports and checks
constexpr std::uint64_t kPilotChunks = 8;      // the first round: estimators balance from it
// A target detector still unscored when the others have met the target: the run goes on
// to this many times the histories they needed before it gives up on it.
constexpr std::uint64_t kUnscoredPatience = 16;

// The chunks of the next round. The first is a short pilot. Without a target, then fixed
// rounds (a progress report each). With one, each later round aims at the histories the
// errors so far predict (error ~ 1 / sqrt(n)) plus 10 %, at least 1/16 of those done (so
// the stopping rule is checked a bounded number of times) and at most as many as done
// (a wrong prediction costs at most a doubling, and progress keeps coming).
// What a target needs, predicted from n done at relative error rel (error ~ 1 / sqrt(n)).
double predicted_for_target(double n, double rel_error, double target) {
  return rel_error > 0 ? n * (rel_error / target) * (rel_error / target) : 0;
}

std::uint64_t next_round_chunks(std::uint64_t done_chunks, double rel_error, double target) {
  if (done_chunks == 0) return kPilotChunks;
  if (target <= 0) return kChunksPerRound;
  if (!std::isfinite(rel_error)) return done_chunks;  // an unscored detector: double
  const double predicted =
      predicted_for_target(static_cast<double>(done_chunks), rel_error, target);
  const double wanted = 1.1 * (predicted - static_cast<double>(done_chunks));
  const std::uint64_t least = std::max<std::uint64_t>(1, done_chunks / 16);
  if (!(wanted > static_cast<double>(least))) return least;
  return std::min(done_chunks, static_cast<std::uint64_t>(std::ceil(wanted)));
}

Estimate estimate(const SampleSum& s, std::uint64_t n) {
  return {s.mean(n), s.standard_error(n)};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Channel target_channel(const SimulationSettings& sim, const TallyLayout& layout) {
  switch (sim.target_quantity) {
    case TargetQuantity::pol:
      return Channel::pol;
    case TargetQuantity::scalar:
      return Channel::scalar;
    case TargetQuantity::diff:
      return Channel::diff;
    default:
      return layout.primary();
  }
}

// The largest relative error of the target quantity over the target detectors; infinite
// where one has never been scored (nothing to divide by, and nothing known). `unscored`
// counts those, and `scored_worst` is the largest over the others.
struct TargetError {
  double worst = 0, scored_worst = 0;
  std::size_t unscored = 0;
};
TargetError target_error(const TallyArray& total, const std::vector<std::size_t>& bins,
                         Channel channel, std::uint64_t n) {
  TargetError e;
  for (std::size_t k : bins) {
    const SampleSum& s = total.sum(k, channel);
    const double mean = total.mean(k, channel, n);
    if (mean == 0) {
      ++e.unscored;
      e.worst = std::numeric_limits<double>::infinity();
      continue;
    }
    const double r = std::fabs(s.standard_error(n) / mean);
    e.worst = std::max(e.worst, r);
    e.scored_worst = std::max(e.scored_worst, r);
  }
  return e;
}

struct ChunkBuffer {
  TallyArray tallies;
  PathCounters counters;
  std::uint64_t histories = 0;
  bool partial = false;  // cut short by the time limit
};

// The pool of chunk buffers and the merge in chunk order. A thread takes a buffer before
// it takes a chunk, so the lowest chunk not yet merged is always being traced by a thread
// that holds one: whatever waits behind it is freed when it is handed in, and the pool
// never deadlocks.
class ChunkMerger {
 public:
  ChunkMerger(const TallyLayout& layout, std::size_t bins, std::size_t limit, TallyArray& total,
              PathCounters& counters, ErrorHistory& history,
              std::chrono::steady_clock::time_point start)
      : layout_(layout),
        bins_(bins),
        limit_(limit),
        total_(total),
        counters_(counters),
        history_(history),
        start_(start) {}

  void start_round(std::uint64_t first_chunk, std::size_t chunks) {
    first_chunk_ = first_chunk;
    ready_.assign(chunks, nullptr);
    next_ = 0;
  }
  // A buffer to trace into, nullptr once the run stops early.
  ChunkBuffer* acquire() {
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
  void give_back(ChunkBuffer* b) {
    std::lock_guard lock(m_);
    free_.push_back(b);
    cv_.notify_all();
  }
  // Chunk c of the round is done: merged now if every one before it is, else kept. A chunk
  // cut short by the time limit is the last merged: the histories merged stay a prefix.
  void hand_in(std::size_t c, ChunkBuffer* b) {
    std::lock_guard lock(m_);
    ready_[c] = b;
    while (!cut_ && next_ < ready_.size() && ready_[next_]) {
      ChunkBuffer* r = ready_[next_];
      total_.merge(r->tallies);
      counters_.merge(r->counters);
      merged_ += r->histories;
      ++next_;
      history_.chunk_merged(first_chunk_ + next_, merged_, seconds_since(start_), total_);
      free_.push_back(r);
      if (r->partial) cut_ = stopping_ = true;
    }
    cv_.notify_all();
  }
  // Histories merged since the run began.
  std::uint64_t merged() const { return merged_; }
  // The largest scores a chunk need keep: those above the merged total's smallest kept.
  void set_tail_floor(TallyArray& t) {
    std::lock_guard lock(m_);
    t.set_tail_floor(total_);
  }
  void stop() {
    std::lock_guard lock(m_);
    stopping_ = true;
    cv_.notify_all();
  }

 private:
  const TallyLayout& layout_;
  std::size_t bins_, limit_;
  TallyArray& total_;
  PathCounters& counters_;
  ErrorHistory& history_;
  std::chrono::steady_clock::time_point start_;
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::unique_ptr<ChunkBuffer>> owned_;
  std::vector<ChunkBuffer*> free_, ready_;
  std::uint64_t first_chunk_ = 0, merged_ = 0;
  std::size_t next_ = 0;
  bool stopping_ = false, cut_ = false;
};

// Buffers beyond one per thread (and one to spare) while they stay small: finished
// chunks then rarely wait for a free one.
std::size_t pool_limit(int threads, const TallyLayout& layout, std::size_t bins) {
  const std::size_t bytes =
      bins * (layout.size() * sizeof(SampleSum) + sizeof(PowerSums)) +
      std::min(bins, TallyArray::kTailBins) * (TallyArray::kTailSize * sizeof(double) + 2);
  const std::size_t spare = std::min<std::size_t>(
      threads + 1, (std::size_t(256) << 20) / std::max<std::size_t>(bytes, 1));
  return static_cast<std::size_t>(threads) + 1 + spare;
}

std::vector<std::size_t> target_bins(const Scene& scene, const SimulationSettings& sim) {
  std::vector<std::size_t> bins;
  if (sim.target_detectors.empty()) {
    for (std::size_t k = 0; k < scene.detectors.size(); ++k)
      bins.push_back(k);
    return bins;
  }
  for (const std::string& name : sim.target_detectors) {
    bool found = false;
    for (std::size_t k = 0; k < scene.detectors.size(); ++k)
      if (scene.detectors[k].name == name) {
        bins.push_back(k);
        found = true;
      }
    if (!found)
      throw std::invalid_argument(fmt::format("target detector '{}' is not in the scene", name));
  }
  return bins;
}

}  // namespace

NonFiniteScore::NonFiniteScore(std::uint64_t h, std::uint64_t s)
    : std::runtime_error(fmt::format(
          "history {} (seed {}) scored a NaN or infinite value: a bug; replay it alone with "
          "--replay-history {} --seed {}",
          h, s, h, s)),
      history(h),
      seed(s) {}

LocalPart local_part(EstimatorKind k) {
  switch (k) {
    case EstimatorKind::local:
      return LocalPart::whole;
    case EstimatorKind::complete:
      return LocalPart::separate;
    default:
      return LocalPart::none;
  }
}

TallyLayout run_layout(const SimulationSettings& sim) {
  const LocalPart local = local_part(sim.estimator);
  return make_layout(sim.transport.polarized, sim.transport.scalar, local != LocalPart::none,
                     local == LocalPart::separate, sim.transport.reweighted);
}

TraceEnd trace_histories(const Estimator& estimator, std::uint64_t seed, LocalPart local,
                         std::uint64_t first, std::uint64_t count, HistoryScores& scratch,
                         TallyArray& tallies, PathCounters& counters,
                         const std::vector<DetectorGrid>& grids, TraceLimits limits) {
  constexpr std::uint64_t kEvery = 16;
  for (std::uint64_t i = first; i < first + count; ++i) {
    if ((i - first) % kEvery == 0 && i > first && limits.traced) *limits.traced += kEvery;
    // At every history: a clock read is some 20 ns, and a slow history may take seconds.
    if (limits.deadline && i > first && std::chrono::steady_clock::now() >= *limits.deadline)
      return {i};
    Rng rng(seed, i);
    scratch.clear();
    estimator.trace(rng, scratch, counters);
    if (!add_history(scratch, local, grids, tallies)) return {i, true};
  }
  if (limits.traced) *limits.traced += (count - 1) % kEvery + 1;
  return {first + count};
}

HistoryScores replay_history(const Scene& scene, const SimulationSettings& sim,
                             std::uint64_t history, PathCounters& counters,
                             const EstimatorMaker& maker) {
  const std::unique_ptr<Estimator> estimator =
      maker ? maker(scene, sim) : make_estimator(sim.estimator, scene, sim.transport);
  HistoryScores scores = history_scores_for(scene);
  Rng rng(sim.seed, history);
  estimator->trace(rng, scores, counters);
  return scores;
}

GlareResult rate_glare(const Scene& scene, const GlareObserver& o, const DetectorResult& eye) {
  constexpr double kPi = std::numbers::pi;
  GlareResult g;
  g.name = o.name;
  g.detector = o.detector;
  g.view = glare_view(scene, o);
  g.background = {eye.indirect.mean / kPi, eye.indirect.err / kPi};
  g.ugr.mean = unified_glare_rating(g.view.sum, g.background.mean);
  // UGR = 8 log10(...) - 8 log10(L_b): d UGR / d L_b = -8 / (ln 10 L_b).
  g.ugr.err = std::isnan(g.ugr.mean) ? std::numeric_limits<double>::quiet_NaN()
                                     : 8 / std::log(10.0) * eye.indirect.err / eye.indirect.mean;
  return g;
}

GridMetrics grid_metrics(const DetectorGrid& g, const std::vector<DetectorResult>& points,
                         const Estimate& average, bool polarized) {
  GridMetrics m;
  m.avg = average;
  const std::size_t n = static_cast<std::size_t>(g.nx) * g.ny;
  for (std::size_t k = g.first; k < g.first + n; ++k) {
    const Estimate& e = polarized ? points[k].pol : points[k].scalar;
    if (k == g.first || e.mean < m.min.mean) m.min = e;
    if (k == g.first || e.mean > m.max.mean) m.max = e;
  }
  if (m.avg.mean > 0) {
    const double u0 = m.min.mean / m.avg.mean;
    const double rel_min = m.min.mean > 0 ? m.min.err / m.min.mean : 0;
    m.u0 = {u0, u0 * std::hypot(rel_min, m.avg.err / m.avg.mean)};
  }
  return m;
}

NonFiniteScore::NonFiniteScore(const std::string& what)
    : std::runtime_error(fmt::format("{} is not a finite number: a bug (please report it with "
                                     "the scene)",
                                     what)) {}

void check_results_finite(const Scene& scene, const RunResult& r) {
  // The names are formatted only for a value that fails: a grid or an image has millions.
  const auto bad = [](const Estimate& e) {
    return !std::isfinite(e.mean) || !std::isfinite(e.err);
  };
  for (std::size_t k = 0; k < r.detectors.size(); ++k) {
    const DetectorResult& d = r.detectors[k];
    const auto name = [&] { return k < scene.detectors.size() ? scene.detectors[k].name : "?"; };
    const std::pair<const Estimate*, const char*> parts[] = {{&d.pol, "E_pol"},
                                                             {&d.scalar, "E_scalar"},
                                                             {&d.diff, "dE"},
                                                             {&d.direct, "E_direct"},
                                                             {&d.indirect, "E_indirect"},
                                                             {&d.local_pol, "E_pol_local"},
                                                             {&d.local_scalar, "E_scalar_local"},
                                                             {&d.missed, "missed"},
                                                             {&d.reweighted, "E_mirror"},
                                                             {&d.reweighted_diff, "dE_angular"}};
    for (const auto& [e, what] : parts)
      if (bad(*e)) throw NonFiniteScore(fmt::format("detector {}'s {}", name(), what));
    for (std::size_t j = 0; j < d.by_light.size(); ++j)
      if (bad(d.by_light[j]))
        throw NonFiniteScore(fmt::format("detector {}'s E from light {}", name(), j));
  }
  for (std::size_t g = 0; g < r.grids.size(); ++g)
    for (const GridMetrics* m : {&r.grids[g].pol, &r.grids[g].scalar})
      for (const Estimate* e : {&m->avg, &m->min, &m->max, &m->u0})
        if (bad(*e))
          throw NonFiniteScore(fmt::format("a metric of grid {}",
                                           g < scene.grids.size() ? scene.grids[g].name : "?"));
  for (const GlareResult& g : r.glare) {
    if (bad(g.background))
      throw NonFiniteScore(fmt::format("observer {}'s background luminance", g.name));
    if (!std::isnan(g.ugr.mean) && bad(g.ugr))
      throw NonFiniteScore(fmt::format("observer {}'s UGR", g.name));
  }
  for (const CameraResult& c : r.cameras)
    for (const std::vector<Estimate>* image :
         {&c.stokes[0], &c.stokes[1], &c.stokes[2], &c.stokes[3], &c.scalar, &c.diff})
      for (std::size_t p = 0; p < image->size(); ++p)
        if (bad((*image)[p])) throw NonFiniteScore(fmt::format("camera {}'s pixel {}", c.name, p));
}

RunResult run_simulation(const Scene& scene, const RunSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const SimulationSettings& sim = settings.simulation;
  const std::vector<std::size_t> targets = target_bins(scene, sim);
  const std::unique_ptr<Estimator> estimator =
      settings.estimator ? settings.estimator(scene, sim)
                         : make_estimator(sim.estimator, scene, sim.transport);
  const int threads = settings.threads > 0 ? settings.threads : omp_get_num_procs();
  const std::size_t n_det = scene.detectors.size();
  // Grid averages after the points, then the breakdown by light.
  const HistoryScores blank = history_scores_for(scene);
  const std::size_t n_light_bins = blank.by_light.size();
  const std::size_t n_tally = n_det + scene.grids.size() + n_light_bins;
  const LocalPart local = local_part(sim.estimator);
  const TallyLayout layout = run_layout(sim);
  const Channel target = target_channel(sim, layout);

  TallyArray total(layout, n_tally);
  if (const ExactDirect* exact = estimator->exact_part()) {
    TallyArray part(layout, n_tally);
    add_history(exact->scores, local, scene.grids, part);
    total.set_offsets(part);
  }
  PathCounters counters;
  ErrorHistory history(n_tally, layout.paired);
  // The FOM trend's clock starts with the histories, not with the estimator's set-up.
  const auto trace_start = std::chrono::steady_clock::now();
  ChunkMerger merger(layout, n_tally, pool_limit(threads, layout, n_tally), total, counters,
                     history, trace_start);
  std::vector<HistoryScores> scratch(threads, blank);

  const auto interrupted = [&] { return settings.interrupt && settings.interrupt->load(); };
  // A scene of cameras alone traces no histories.
  const std::uint64_t max_n = scene.detectors.empty() ? 0 : sim.max_histories();
  const std::uint64_t n_chunks = (max_n + kChunk - 1) / kChunk;
  std::uint64_t done = 0;  // histories merged so far: always a prefix of 0, 1, 2, ...
  StopReason reason = StopReason::histories;
  TargetError error;
  std::uint64_t converged_at = 0;  // histories when every scored target met the target
  std::uint64_t round_size = 0;
  std::atomic<std::uint64_t> bad_history{std::numeric_limits<std::uint64_t>::max()};
  // Rounds may be long: the time limit is looked at within chunks, and the progress line
  // is also refreshed every second from the histories traced (errors as of the last round).
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(sim.time_limit));
  std::atomic<std::uint64_t> traced{0};
  std::mutex progress_lock;
  const auto report = [&](const Progress& p) {
    std::lock_guard lock(progress_lock);
    settings.progress(p);
  };
  std::atomic<bool> running{true};
  // Not known before the first round ends.
  std::atomic<double> last_error{std::numeric_limits<double>::quiet_NaN()};
  std::thread ticker;
  if (settings.progress && max_n > 0)
    ticker = std::thread([&] {
      auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      while (running) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (std::chrono::steady_clock::now() < next) continue;
        next += std::chrono::seconds(1);
        Progress p;
        p.done = std::min(traced.load(), max_n);
        p.total = max_n;
        p.elapsed = seconds_since(start);
        p.rel_error = last_error.load();
        p.target_rel_error = sim.target_rel_error;
        p.time_limit = sim.time_limit;
        report(p);
      }
    });
  // Stops the ticker however the loop ends (an exception included).
  struct Join {
    std::atomic<bool>& running;
    std::thread& t;
    void stop() {
      running = false;
      if (t.joinable()) t.join();
    }
    ~Join() { stop(); }
  } join{running, ticker};
  for (std::uint64_t round_start = 0; round_start < n_chunks; round_start += round_size) {
    round_size = next_round_chunks(round_start, error.worst, sim.target_rel_error);
    const auto in_round = static_cast<std::int64_t>(std::min(round_size, n_chunks - round_start));
    merger.start_round(round_start, static_cast<std::size_t>(in_round));
    // Threads take chunks in index order and finish every chunk they take, so whatever
    // the time limit stops, the chunks done form a prefix of the round.
    std::atomic<std::int64_t> next{0};
    std::atomic<bool> out_of_time{false};
#pragma omp parallel num_threads(threads)
    {
      HistoryScores& mine = scratch[omp_get_thread_num()];
      for (;;) {
        if (sim.time_limit > 0 && seconds_since(start) >= sim.time_limit) out_of_time = true;
        if (out_of_time || interrupted()) break;
        ChunkBuffer* buffer = merger.acquire();
        if (!buffer) break;
        const std::int64_t c = next++;
        if (c >= in_round) {
          merger.give_back(buffer);
          break;
        }
        buffer->tallies.clear();
        merger.set_tail_floor(buffer->tallies);
        buffer->counters = {};
        const std::uint64_t first = (round_start + c) * kChunk;
        const std::uint64_t count = std::min(kChunk, max_n - first);
        const TraceEnd end = trace_histories(*estimator, sim.seed, local, first, count, mine,
                                             buffer->tallies, buffer->counters, scene.grids,
                                             {sim.time_limit > 0 ? &deadline : nullptr, &traced});
        buffer->histories = end.end - first;
        buffer->partial = !end.bad && end.end < first + count;
        if (buffer->partial) out_of_time = true;
        if (end.bad) {
          const std::uint64_t bad = end.end;
          // Every chunk before this one was taken before it and is finished: the smallest
          // index recorded is the run's first bad history.
          std::uint64_t seen = bad_history.load();
          while (bad < seen && !bad_history.compare_exchange_weak(seen, bad)) {
          }
          merger.give_back(buffer);
          merger.stop();
          break;
        }
        merger.hand_in(static_cast<std::size_t>(c), buffer);
      }
    }
    if (bad_history.load() != std::numeric_limits<std::uint64_t>::max())
      throw NonFiniteScore(bad_history.load(), sim.seed);
    done = merger.merged();
    error = target_error(total, targets, target, done);
    last_error = error.worst;
    if (settings.progress) {
      Progress p;
      p.done = done;
      p.total = max_n;
      p.elapsed = seconds_since(start);
      p.rel_error = error.worst;
      p.target_rel_error = sim.target_rel_error;
      p.time_limit = sim.time_limit;
      if (sim.target_rel_error > 0 && std::isfinite(error.worst))
        p.predicted = std::max<std::uint64_t>(
            done, static_cast<std::uint64_t>(predicted_for_target(
                      static_cast<double>(done), error.worst, sim.target_rel_error)));
      report(p);
    }
    if (interrupted()) {
      reason = StopReason::interrupted;
      break;
    }
    if (out_of_time) {
      reason = StopReason::time_limit;
      break;
    }
    if (sim.target_rel_error > 0 && done > 0) {
      if (error.worst < sim.target_rel_error) {
        reason = StopReason::target_rel_error;
        break;
      }
      // Unscored target detectors cannot converge: give up on them once the others have
      // long met the target.
      if (error.unscored > 0 && error.scored_worst < sim.target_rel_error) {
        if (converged_at == 0) converged_at = done;
        if (done >= kUnscoredPatience * converged_at) {
          reason = StopReason::unscored;
          break;
        }
      }
    }
    // Between rounds, while no thread traces: the estimator may rebalance its work from
    // the tallies so far (a deterministic function of them: reproducibility holds).
    if (round_start == 0) estimator->balance(total, done, counters);
  }

  join.stop();  // the histories' progress line ends here (cameras report their own)
  if (reason == StopReason::interrupted && done == 0 && max_n > 0) throw RunInterrupted();
  RunResult r;
  r.histories = done;
  r.seconds = seconds_since(start);
  r.threads = threads;
  r.settings = sim;
  r.stop_reason = reason;
  r.counters = counters;
  r.specular_split = estimator->specular_split();
  if (const ExactDirect* exact = estimator->exact_part()) r.direct_by_light = exact->per_light;
  r.has_local_part = local != LocalPart::none;
  for (std::size_t k = 0; k < n_det; ++k) {
    // The histories' estimate plus the part computed exactly (without error).
    const auto e = [&](Channel c) {
      Estimate x = estimate(total.sum_or_zero(k, c), done);
      x.mean += total.offset(k, c);
      return x;
    };
    DetectorResult d;
    d.pol = e(Channel::pol);
    d.scalar = e(Channel::scalar);
    d.diff = e(Channel::diff);
    d.direct = e(Channel::direct);
    d.indirect = e(Channel::indirect);
    d.local_pol = e(Channel::local_pol);
    d.local_scalar = e(Channel::local_scalar);
    d.missed = e(Channel::missed);
    d.reweighted = e(Channel::reweighted);
    d.reweighted_diff = e(Channel::reweighted_diff);
    if (done > 1) {
      const double n = static_cast<double>(done);
      // Of the histories' scores: the exact part adds no covariance.
      const double cross =
          total.power_sums(k).diff_scalar / n -
          total.sum(k, Channel::diff).mean(done) * total.sum(k, Channel::scalar).mean(done);
      d.cov_diff_scalar = cross * n / (n - 1) / n;
    }
    d.checks = check_tally(total, k, done, r.seconds, seconds_since(trace_start), history);
    if (layout.paired)
      d.diff_checks =
          check_tally(total, k, done, r.seconds, seconds_since(trace_start), history, Checked::dE);
    r.detectors.push_back(d);
  }
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    const auto avg = [&](Channel c) {
      Estimate x = estimate(total.sum(n_det + g, c), done);
      x.mean += total.offset(n_det + g, c);
      return x;
    };
    r.grids.push_back(
        {grid_metrics(scene.grids[g], r.detectors, avg(Channel::pol), true),
         grid_metrics(scene.grids[g], r.detectors, avg(Channel::scalar), false),
         check_tally(total, n_det + g, done, r.seconds, seconds_since(trace_start), history)});
  }
  for (const GlareObserver& o : scene.observers)
    r.glare.push_back(rate_glare(scene, o, r.detectors[o.detector]));
  for (std::size_t c = 0; c < scene.cameras.size(); ++c) {
    // A camera the interruption cut short, or did not let begin (it then skips every
    // row), is left out.
    CameraResult image =
        render_camera(scene, c, sim, threads, settings.progress, settings.interrupt);
    if (interrupted()) {
      r.stop_reason = StopReason::interrupted;
      break;
    }
    r.cameras.push_back(std::move(image));
  }
  // E by light: each entry's bin after the grids'.
  const std::size_t first_light_bin = n_det + scene.grids.size();
  for (std::size_t k = 0; k < n_det && n_light_bins > 0; ++k) {
    if (blank.light_row_of[k] < 0) continue;
    std::vector<Estimate>& by = r.detectors[k].by_light;
    for (int j = 0; j < blank.lights; ++j) {
      const std::size_t bin =
          first_light_bin + static_cast<std::size_t>(blank.light_row_of[k]) * blank.lights + j;
      Estimate x = estimate(total.sum(bin, layout.primary()), done);
      x.mean += total.offset(bin, layout.primary());
      by.push_back(x);
    }
  }
  check_results_finite(scene, r);
  return r;
}

}  // namespace stokeslux
