#include "run/runner.h"

#include "run/thread_start.h"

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
#include "run/chunk_merger.h"
#include "run/estimator_choice.h"
#include "transport/estimator_factory.h"

namespace stokeslux {

namespace {

constexpr std::uint64_t kChunk = kHistoriesPerChunk;
constexpr std::uint64_t kChunksPerRound = 64;  // chunks between progress reports and checks
constexpr std::uint64_t kPilotChunks = 8;      // the first round: estimators balance from it
// A target detector still unscored when the others have met the target: the run goes on
// to this many times the histories they needed before it gives up on it.
constexpr std::uint64_t kUnscoredPatience = 16;

// What a target needs, predicted from n done at relative error rel (error ~ 1 / sqrt(n)).
double predicted_for_target(double n, double rel_error, double target) {
  return rel_error > 0 ? n * (rel_error / target) * (rel_error / target) : 0;
}

// The chunks of the next round. The first is a short pilot. Without a target, then fixed
// rounds (a progress report each). With one, each later round aims at the histories the
// errors so far predict (error ~ 1 / sqrt(n)) plus 10 %, at least 1/16 of those done (so
// the stopping rule is checked a bounded number of times) and at most as many as done
// (a wrong prediction costs at most a doubling, and progress keeps coming).
//
// Without a target the rounds' ends decide nothing the numbers depend on (the chunks merge
// in their order whatever the rounds), so they grow with the MPI ranks: every rank has
// chunks in each. With a target they do: where the run stops must not depend on the ranks.
std::uint64_t next_round_chunks(std::uint64_t done_chunks, double rel_error, double target,
                                int ranks) {
  if (done_chunks == 0) return kPilotChunks;
  if (target <= 0)
    return std::max<std::uint64_t>(kChunksPerRound, 4 * static_cast<std::uint64_t>(ranks));
  if (!std::isfinite(rel_error)) return done_chunks;  // an unscored detector: double
  const double predicted =
      predicted_for_target(static_cast<double>(done_chunks), rel_error, target);
  const double wanted = 1.1 * (predicted - static_cast<double>(done_chunks));
  const std::uint64_t least = std::max<std::uint64_t>(1, done_chunks / 16);
  if (!(wanted > static_cast<double>(least))) return least;
  return std::min(done_chunks, static_cast<std::uint64_t>(std::ceil(wanted)));
}

// A bin's channel after n histories: its mean (the part computed exactly included) and
// standard error; zero for a channel the layout does not keep.
Estimate estimate(const TallyArray& t, std::size_t bin, Channel c, std::uint64_t n) {
  if (!t.layout().has(c)) return {};
  return {t.mean(bin, c, n), t.standard_error(bin, c, n)};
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
    const double mean = total.mean(k, channel, n);
    if (mean == 0) {
      ++e.unscored;
      e.worst = std::numeric_limits<double>::infinity();
      continue;
    }
    const double r = std::fabs(total.standard_error(k, channel, n) / mean);
    e.worst = std::max(e.worst, r);
    e.scored_worst = std::max(e.scored_worst, r);
  }
  return e;
}

// Buffers beyond one per thread (and one to spare) while they stay small: finished
// chunks then rarely wait for a free one.
std::size_t buffer_bytes(const TallyLayout& layout, std::size_t bins) {
  const auto randomizations = static_cast<std::size_t>(std::max(layout.randomizations, 0));
  return bins * (layout.size() * (sizeof(SampleSum) + randomizations * sizeof(double)) +
                 sizeof(PowerSums)) +
         std::min(bins, TallyArray::kTailBins) * (TallyArray::kTailSize * sizeof(double) + 2);
}

std::size_t pool_limit(int threads, const TallyLayout& layout, std::size_t bins) {
  const std::size_t spare = std::min<std::size_t>(
      threads + 1, (std::size_t(256) << 20) / std::max<std::size_t>(buffer_bytes(layout, bins), 1));
  return static_cast<std::size_t>(threads) + 1 + spare;
}

// The root's buffers for chunks received ahead of the merge: two per other rank, in at
// most 256 MB (and at least two).
std::size_t remote_pool_limit(int ranks, const TallyLayout& layout, std::size_t bins) {
  const std::size_t fit =
      (std::size_t(256) << 20) / std::max<std::size_t>(buffer_bytes(layout, bins), 1);
  return std::max<std::size_t>(2, std::min<std::size_t>(2 * (ranks - 1), fit));
}

}  // namespace

std::vector<std::size_t> target_bins(const Scene& scene, const SimulationSettings& sim) {
  std::vector<std::size_t> bins;
  if (sim.target_detectors.empty()) {
    // Every detector but the grid points a grid leaves out (inside solids: they never score).
    std::vector<unsigned char> skip(scene.detectors.size(), 0);
    for (const DetectorGrid& g : scene.grids)
      for (std::size_t k = 0; k < g.points(); ++k)
        skip[g.first + k] = g.is_left_out(k);
    for (std::size_t k = 0; k < scene.detectors.size(); ++k)
      if (!skip[k]) bins.push_back(k);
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
  TallyLayout layout =
      make_layout(sim.transport.polarized, sim.transport.scalar, local != LocalPart::none,
                  local == LocalPart::separate, sim.transport.reweighted);
  layout.randomizations = sim.randomizations;
  return layout;
}

std::size_t run_bins(const Scene& scene) {
  return scene.detectors.size() + scene.grids.size() + history_scores_for(scene).by_light.size();
}

TraceEnd trace_histories(const Estimator& estimator, const HistoryStreams& streams, LocalPart local,
                         std::uint64_t first, std::uint64_t count, HistoryScores& scratch,
                         TallyArray& tallies, PathCounters& counters,
                         const std::vector<DetectorGrid>& grids, TraceLimits limits) {
  constexpr std::uint64_t kEvery = 16;
  for (std::uint64_t i = first; i < first + count; ++i) {
    if ((i - first) % kEvery == 0 && i > first && limits.traced) *limits.traced += kEvery;
    // At every history: a clock read is some 20 ns, and a slow history may take seconds.
    if (limits.deadline && i > first && std::chrono::steady_clock::now() >= *limits.deadline)
      return {i};
    Rng rng = streams(i);
    scratch.clear();
    estimator.trace(rng, scratch, counters);
    if (!add_history(scratch, local, grids, tallies, streams.randomization(i))) return {i, true};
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
  Rng rng = history_streams(sim)(history);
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
                         const Estimate& average, bool polarized, double outside) {
  GridMetrics m;
  m.avg = average;
  // Over the points the grid counts (DetectorGrid::left_out).
  const std::size_t n = g.counted();
  bool first = true;
  for (std::size_t k = 0; k < g.points(); ++k) {
    if (g.is_left_out(k)) continue;
    const Estimate& e = polarized ? points[g.first + k].pol : points[g.first + k].scalar;
    if (first || e.mean < m.min.mean) m.min = e;
    if (first || e.mean > m.max.mean) m.max = e;
    first = false;
  }
  if (m.avg.mean > 0) {
    const double u0 = m.min.mean / m.avg.mean;
    const double rel_min = m.min.mean > 0 ? m.min.err / m.min.mean : 0;
    m.u0 = {u0, u0 * std::hypot(rel_min, m.avg.err / m.avg.mean)};
  }
  if (outside > 0 && n > 0) {
    // The points in increasing order of their means: the median and the 5th percentile
    // (the value 95 % of the points reach) are points of the grid, with their errors.
    std::vector<Estimate> e;
    e.reserve(n);
    for (std::size_t k = 0; k < g.points(); ++k)
      if (!g.is_left_out(k))
        e.push_back(polarized ? points[g.first + k].pol : points[g.first + k].scalar);
    std::sort(e.begin(), e.end(),
              [](const Estimate& a, const Estimate& b) { return a.mean < b.mean; });
    const auto df = [&](const Estimate& x) {
      return Estimate{100 * x.mean / outside, 100 * x.err / outside};
    };
    m.has_df = true;
    m.df_avg = df(m.avg);
    m.df_median = df(e[(n - 1) / 2]);
    m.df_95 = df(e[static_cast<std::size_t>(std::floor(0.05 * static_cast<double>(n - 1)))]);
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
      for (std::size_t p = 0; p < image->size(); ++p) {
        // One sample per pixel: the error is unknown (NaN) by design, the value is not.
        const Estimate& e = (*image)[p];
        if (c.samples < 2 ? !std::isfinite(e.mean) : bad(e))
          throw NonFiniteScore(fmt::format("camera {}'s pixel {}", c.name, p));
      }
}

int run_threads(const RunSettings& settings, const Team& team) {
  // Ranks sharing a machine share its cores.
  return settings.threads > 0 ? settings.threads
                              : std::max(1, omp_get_num_procs() / team.ranks_on_this_machine());
}

RunResult run_simulation(const Scene& scene, const RunSettings& settings) {
  if (settings.simulation.estimator_auto && settings.resume)
    throw std::invalid_argument(
        "estimator auto cannot resume a checkpoint: the run's estimator is not known");
  if (settings.simulation.estimator_auto && !settings.estimator) {
    // Pilots first (run/estimator_choice.h), then the run of the estimator they picked, in
    // what is left of the time limit. No detector, nothing to measure: complete (cameras
    // walk backwards whatever the estimator).
    RunSettings chosen = settings;
    chosen.simulation.estimator_auto = false;
    if (scene.detectors.empty()) return run_simulation(scene, chosen);
    const auto pilots_start = std::chrono::steady_clock::now();
    const EstimatorChoice choice = choose_estimator(scene, settings);
    chosen.simulation.estimator = choice.picked;
    if (chosen.simulation.time_limit > 0)
      chosen.simulation.time_limit =
          std::max(chosen.simulation.time_limit - seconds_since(pilots_start),
                   0.5 * chosen.simulation.time_limit);
    RunResult r = run_simulation(scene, chosen);
    r.estimator_choice = choice;
    r.settings.time_limit = settings.simulation.time_limit;  // the one asked for
    return r;
  }
  const auto start = std::chrono::steady_clock::now();
  const SimulationSettings& sim = settings.simulation;
  Team& team = settings.team ? *settings.team : solo_team();
  const bool root = team.root(), many = team.size() > 1;
  const std::vector<std::size_t> targets = target_bins(scene, sim);
  const std::unique_ptr<Estimator> estimator =
      settings.estimator ? settings.estimator(scene, sim)
                         : make_estimator(sim.estimator, scene, sim.transport);
  const int threads = run_threads(settings, team);
  check_threads_can_start(threads);
  const std::size_t n_det = scene.detectors.size();
  // Grid averages after the points, then the breakdown by light.
  const HistoryScores blank = history_scores_for(scene);
  const std::size_t n_light_bins = blank.by_light.size();
  const std::size_t n_tally = run_bins(scene);
  const LocalPart local = local_part(sim.estimator);
  const TallyLayout layout = run_layout(sim);
  const Channel target = target_channel(sim, layout);
  const std::function<void(const Progress&)> progress = root ? settings.progress : nullptr;

  RunState state(layout, n_tally);
  TallyArray& total = state.total;
  PathCounters& counters = state.counters;
  ErrorHistory& history = state.history;
  if (settings.resume) {
    // Of the same scene (the caller checked): its numbers, and where it stood.
    ByteWriter copy;
    settings.resume->write(copy);
    ByteReader in(copy.bytes());
    state.read(in);
    estimator->restore_balance(state.balance);
  }
  if (const ExactDirect* exact = estimator->exact_part()) {
    TallyArray part(layout, n_tally);
    add_history(exact->scores, local, scene.grids, part);
    total.set_offsets(part);
  }
  // The FOM trend's clock starts with the histories, not with the estimator's set-up
  // (and goes on from a resumed run's).
  const auto trace_start = std::chrono::steady_clock::now() -
                           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(state.traced_seconds));
  const double earlier_seconds = state.seconds;  // the sittings before this one
  ChunkMerger merger(layout, n_tally, pool_limit(threads, layout, n_tally), total, counters,
                     history, trace_start, team, static_cast<bool>(settings.checkpoint),
                     remote_pool_limit(team.size(), layout, n_tally));
  merger.set_merged(state.done);
  merger.start_round(state.round_start, 0, static_cast<std::size_t>(state.round_merged));
  std::vector<HistoryScores> scratch(threads, blank);

  const auto interrupted = [&] { return settings.interrupt && settings.interrupt->load(); };
  // A scene of cameras alone traces no histories.
  const std::uint64_t max_n = scene.detectors.empty() ? 0 : sim.max_histories();
  const std::uint64_t n_chunks = (max_n + kChunk - 1) / kChunk;
  std::uint64_t& done = state.done;  // histories merged so far: always a prefix of 0, 1, 2, ...
  StopReason reason = StopReason::histories;
  TargetError error = target_error(total, targets, target, done);
  // Rounds may be long: the time limit is looked at within chunks, and the progress line
  // is also refreshed every second from the histories traced (errors as of the last round).
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(sim.time_limit));
  std::atomic<std::uint64_t> traced{done};
  std::mutex progress_lock;
  const auto report = [&](const Progress& p) {
    std::lock_guard lock(progress_lock);
    progress(p);
  };
  std::atomic<bool> running{true};
  // Not known before the first round ends.
  std::atomic<double> last_error{std::numeric_limits<double>::quiet_NaN()};
  std::thread ticker;
  if (progress && max_n > 0)
    ticker = std::thread([&] {
      auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
      while (running) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (std::chrono::steady_clock::now() < next) continue;
        next += std::chrono::seconds(1);
        Progress p;
        // With other ranks, the root's histories merged (its own traced are a share).
        p.done = std::min(many ? merger.merged() : traced.load(), max_n);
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

  // Checkpoints: where the run stands (at the round's start, within it or past it).
  auto last_checkpoint = std::chrono::steady_clock::now();
  const auto checkpoint = [&](std::uint64_t round_start, std::uint64_t round_size, bool stopping) {
    if (!root || !settings.checkpoint) return;
    if (!stopping && seconds_since(last_checkpoint) < settings.checkpoint_every) return;
    state.seconds = earlier_seconds + seconds_since(start);
    state.traced_seconds = seconds_since(trace_start);
    state.balance = estimator->balance_state();
    std::optional<MergedPrefix>& prefix = merger.prefix();
    if (prefix) {
      // Cut by the time limit: the boundary before the chunk cut short.
      RunState before;
      before.total = std::move(prefix->total);
      before.counters = prefix->counters;
      before.history = std::move(prefix->history);
      before.done = prefix->histories;
      before.round_start = round_start;
      before.round_chunks = round_size;
      before.round_merged = prefix->round_chunks_merged;
      before.converged_at = state.converged_at;
      before.balanced = state.balanced;
      before.balance = state.balance;
      before.seconds = state.seconds;
      before.traced_seconds = state.traced_seconds;
      prefix.reset();
      settings.checkpoint(before);
    } else if (merger.round_merged() < round_size) {
      // Within the round (interrupted, or the run's last round, shorter than its size).
      state.round_start = round_start;
      state.round_chunks = round_size;
      state.round_merged = merger.round_merged();
      settings.checkpoint(state);
    } else {
      state.round_start = round_start + round_size;
      state.round_chunks = state.round_merged = 0;
      settings.checkpoint(state);
    }
    last_checkpoint = std::chrono::steady_clock::now();
  };

  // Collective: the root's tallies (total, counters, error history) to every rank.
  const auto share_tallies = [&] {
    if (!many) return;
    ByteWriter out;
    if (root) state.write_tallies(out);
    team.broadcast(out.bytes());
    if (!root) {
      ByteReader in(out.bytes());
      state.read_tallies(in);
    }
  };

  // The end of a round on every rank: the root decides from the merged tallies whether
  // the run goes on, and tells the others (with the round's error, from which every rank
  // sizes the next round alike). `any_interrupted`, `any_out_of_time`: on some rank.
  const auto decide = [&](bool any_interrupted, bool any_out_of_time) {
    std::int64_t code = -1;
    std::uint64_t bad = std::numeric_limits<std::uint64_t>::max();
    if (root) {
      if (const auto b = merger.bad_history()) bad = *b;
      done = merger.merged();
      error = target_error(total, targets, target, done);
      last_error = error.worst;
      if (progress) {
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
      if (any_interrupted) {
        code = static_cast<std::int64_t>(StopReason::interrupted);
      } else if (any_out_of_time) {
        code = static_cast<std::int64_t>(StopReason::time_limit);
      } else if (sim.target_rel_error > 0 && done > 0) {
        if (error.worst < sim.target_rel_error) {
          code = static_cast<std::int64_t>(StopReason::target_rel_error);
        } else if (error.unscored > 0 && error.scored_worst < sim.target_rel_error) {
          // Unscored target detectors cannot converge: give up on them once the others
          // have long met the target.
          if (state.converged_at == 0) state.converged_at = done;
          if (done >= kUnscoredPatience * state.converged_at)
            code = static_cast<std::int64_t>(StopReason::unscored);
        }
      }
    }
    if (many) {
      ByteWriter out;
      out.put(code);
      out.put(bad);
      out.put(done);
      out.put(error.worst);
      out.put_vector(TallyArray::tail_floors(total));
      team.broadcast(out.bytes());
      ByteReader in(out.bytes());
      code = in.get<std::int64_t>();
      bad = in.get<std::uint64_t>();
      done = in.get<std::uint64_t>();
      error.worst = in.get<double>();
      merger.set_remote_floors(in.get_vector<double>(out.bytes().size()));
    }
    if (bad != std::numeric_limits<std::uint64_t>::max()) throw NonFiniteScore(bad, sim.seed);
    if (code >= 0) {
      reason = static_cast<StopReason>(code);
      return true;
    }
    // After the pilot, while no thread traces: the estimator may rebalance its work from
    // the tallies so far (a deterministic function of them: reproducibility holds; every
    // rank gets the root's to balance alike). Only at the pilot's end, whatever the run was
    // asked for: a run of fewer histories that balanced where it stopped would leave a
    // checkpoint whose resumption differs from a straight run.
    if (!state.balanced && done >= kPilotChunks * kChunk) {
      share_tallies();
      estimator->balance(total, done, counters);
      state.balanced = true;
    }
    return false;
  };

  std::uint64_t round_start = state.round_start, round_size = state.round_chunks;
  std::uint64_t resumed_in_round = state.round_merged;
  std::uint64_t last_start = round_start, last_size = round_size;
  // Resumed at a round's end: its stopping rules first (they may differ from the last
  // sitting's; looking again is harmless).
  bool stopped = false;
  if (settings.resume && round_size == 0 && done > 0) {
    std::vector<std::int64_t> flags = {interrupted() ? 1 : 0};
    team.max_all(flags);
    stopped = decide(flags[0] != 0, false);
  }
  for (; !stopped && round_start < n_chunks; round_start += round_size) {
    if (resumed_in_round == 0)
      round_size = next_round_chunks(round_start, error.worst, sim.target_rel_error, team.size());
    const auto in_round = std::min(round_size, n_chunks - round_start);
    merger.start_round(round_start, static_cast<std::size_t>(in_round),
                       static_cast<std::size_t>(std::min(resumed_in_round, in_round)));
    resumed_in_round = 0;
    // Threads take this rank's chunks in index order and finish every chunk they take, so
    // whatever the time limit stops, the chunks done form a prefix of the round.
    std::atomic<std::uint64_t> next{0};
    std::atomic<bool> out_of_time{false};
#pragma omp parallel num_threads(threads)
    {
      HistoryScores& mine = scratch[omp_get_thread_num()];
      for (;;) {
        if (sim.time_limit > 0 && seconds_since(start) >= sim.time_limit) out_of_time = true;
        if (out_of_time || interrupted()) break;
        ChunkBuffer* buffer = merger.acquire();
        if (!buffer) break;
        const std::uint64_t c = merger.first_local() + next++ * merger.step();
        if (c >= in_round) {
          merger.give_back(buffer);
          break;
        }
        buffer->tallies.clear();
        merger.set_tail_floor(buffer->tallies);
        buffer->counters = {};
        const std::uint64_t first = (round_start + c) * kChunk;
        const std::uint64_t count = std::min(kChunk, max_n - first);
        const TraceEnd end = trace_histories(*estimator, history_streams(sim), local, first, count,
                                             mine, buffer->tallies, buffer->counters, scene.grids,
                                             {sim.time_limit > 0 ? &deadline : nullptr, &traced});
        buffer->histories = end.end - first;
        buffer->bad_history = end.end;
        buffer->end = end.bad                   ? ChunkBuffer::End::bad
                      : end.end < first + count ? ChunkBuffer::End::cut
                                                : ChunkBuffer::End::whole;
        if (buffer->end == ChunkBuffer::End::cut) out_of_time = true;
        // This rank's chunks after a bad one are not needed: the run ends with it.
        if (end.bad) merger.stop();
        merger.hand_in(static_cast<std::size_t>(c), buffer);
      }
    }
    merger.finish_round();
    std::vector<std::int64_t> flags = {interrupted() ? 1 : 0, out_of_time ? 1 : 0};
    team.max_all(flags);
    stopped = decide(flags[0] != 0, flags[1] != 0);
    checkpoint(round_start, round_size, stopped);
    last_start = round_start;
    last_size = round_size;
  }
  if (!stopped) checkpoint(last_start, last_size, true);  // every history asked for was done

  join.stop();  // the histories' progress line ends here (cameras report their own)
  if (reason == StopReason::interrupted && done == 0 && max_n > 0) throw RunInterrupted();
  // Every rank reports the root's tallies: whatever it computes from them (an error too)
  // is the same on every rank.
  if (max_n > 0) share_tallies();
  RunResult r;
  r.histories = done;
  r.seconds = earlier_seconds + seconds_since(start);
  r.ranks = team.size();
  r.threads = threads;
  r.settings = sim;
  r.stop_reason = reason;
  r.counters = counters;
  r.specular_split = estimator->specular_split();
  if (const ExactDirect* exact = estimator->exact_part()) r.direct_by_light = exact->per_light;
  r.has_local_part = local != LocalPart::none;
  for (std::size_t k = 0; k < n_det; ++k) {
    // The histories' estimate plus the part computed exactly (without error).
    const auto e = [&](Channel c) { return estimate(total, k, c, done); };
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
    if (layout.randomizations > 0) {
      d.cov_diff_scalar = total.mean_covariance(k, Channel::diff, Channel::scalar, done);
    } else if (done > 1) {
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
  r.daylight_reference = daylight_reference(scene);
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    const auto avg = [&](Channel c) { return estimate(total, n_det + g, c, done); };
    GridResult gr;
    gr.pol =
        grid_metrics(scene.grids[g], r.detectors, avg(Channel::pol), true, r.daylight_reference);
    gr.scalar = grid_metrics(scene.grids[g], r.detectors, avg(Channel::scalar), false,
                             r.daylight_reference);
    gr.checks = check_tally(total, n_det + g, done, r.seconds, seconds_since(trace_start), history);
    if (layout.paired) {
      gr.has_diff = true;
      gr.diff = avg(Channel::diff);
    }
    r.grids.push_back(gr);
  }
  for (const GlareObserver& o : scene.observers)
    r.glare.push_back(rate_glare(scene, o, r.detectors[o.detector]));
  for (std::size_t c = 0; c < scene.cameras.size(); ++c) {
    // A camera the interruption cut short, or did not let begin (it then skips every
    // row), is left out.
    std::optional<CameraResult> image =
        render_camera(scene, c, sim, threads, progress, settings.interrupt, team);
    if (!image) {
      r.stop_reason = StopReason::interrupted;
      break;
    }
    r.cameras.push_back(std::move(*image));
  }
  // E by light: each entry's bin after the grids'.
  const std::size_t first_light_bin = n_det + scene.grids.size();
  for (std::size_t k = 0; k < n_det && n_light_bins > 0; ++k) {
    if (blank.light_row_of[k] < 0) continue;
    std::vector<Estimate>& by = r.detectors[k].by_light;
    for (int j = 0; j < blank.lights; ++j) {
      const std::size_t bin =
          first_light_bin + static_cast<std::size_t>(blank.light_row_of[k]) * blank.lights + j;
      by.push_back(estimate(total, bin, layout.primary(), done));
    }
  }
  check_results_finite(scene, r);
  return r;
}

}  // namespace stokeslux
