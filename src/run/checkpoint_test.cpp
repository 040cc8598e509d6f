// Checkpoints (run/checkpoint.h) and resumed runs: a run resumed from where another
// stopped ends bit-identical to one never stopped; a checkpoint that is not this run's is
// refused with what differs.
#include "run/checkpoint.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/rng.h"
#include "io/scene_file.h"
#include "run/runner.h"

namespace stokeslux {
namespace {

namespace fs = std::filesystem;

const char* kRoom = R"(
materials: {wall: {type: mix, specular_fraction: 0.6, ior: 1.5, diffuse_reflectance: 0.5}}
surfaces: [{type: box, min: [0, 0, 0], max: [1, 1, 1], material: wall, facing: inward}]
lights: [{type: disc, center: [0.5, 0.5, 0.9999], normal: [0, 0, -1], radius: 0.05, flux: 1000}]
detectors:
  - {position: [0.25, 0.25, 0], normal: [0, 0, 1]}
  - {position: [0.5, 0.5, 0], normal: [0, 0, 1]}
  - {type: grid, name: g, corner: [0.1, 0.1, 0.001], u: [0.8, 0, 0], v: [0, 0.8, 0], nx: 3, ny: 3}
simulation: {estimator: complete}
)";

struct Job {
  SceneFile file;
  RunSettings settings;
  std::optional<RunState> saved;  // the last checkpoint
};

Job make_job(const std::vector<Override>& o = {}) {
  Job r{load_scene_text(kRoom, "room", o), {}, {}};
  r.settings.simulation = r.file.settings;
  r.settings.threads = 2;
  return r;
}

RunResult run_saving(Job& r) {
  r.settings.checkpoint = [&r](const RunState& s) {
    // Through bytes, as a file would hold it.
    ByteWriter out;
    s.write(out);
    r.saved.emplace(run_layout(r.settings.simulation), run_bins(r.file.scene));
    ByteReader in(out.bytes());
    r.saved->read(in);
  };
  return run_simulation(r.file.scene, r.settings);
}

void expect_same_numbers(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.histories, b.histories);
  ASSERT_EQ(a.detectors.size(), b.detectors.size());
  for (std::size_t k = 0; k < a.detectors.size(); ++k) {
    const DetectorResult &x = a.detectors[k], &y = b.detectors[k];
    for (const auto& [p, q] : {std::pair{x.pol, y.pol},
                               {x.scalar, y.scalar},
                               {x.diff, y.diff},
                               {x.direct, y.direct},
                               {x.local_pol, y.local_pol}}) {
      EXPECT_EQ(p.mean, q.mean) << k;  // bit for bit
      EXPECT_EQ(p.err, q.err) << k;
    }
    EXPECT_EQ(x.checks.vov, y.checks.vov) << k;
    EXPECT_EQ(x.checks.tail_slope, y.checks.tail_slope) << k;
    EXPECT_EQ(x.checks.r_decline, y.checks.r_decline) << k;
  }
  ASSERT_EQ(a.grids.size(), b.grids.size());
  EXPECT_EQ(a.grids[0].pol.avg.mean, b.grids[0].pol.avg.mean);
  EXPECT_EQ(a.grids[0].pol.avg.err, b.grids[0].pol.avg.err);
  EXPECT_EQ(a.specular_split, b.specular_split);
  EXPECT_EQ(a.counters.collisions, b.counters.collisions);
}

TEST(Checkpoint, ARunExtendedFromItsLastCheckpointEqualsOneRunThatFar) {
  // 10 chunks, then on to 20,000 histories: the second run continues the first's round.
  Job first = make_job({{"simulation.histories", "10240"}});
  const RunResult a = run_saving(first);
  ASSERT_TRUE(first.saved);
  EXPECT_EQ(first.saved->done, 10240u);
  Job more = make_job({{"simulation.histories", "20000"}});
  more.settings.resume = &*first.saved;
  const RunResult resumed = run_simulation(more.file.scene, more.settings);
  Job whole = make_job({{"simulation.histories", "20000"}});
  expect_same_numbers(run_simulation(whole.file.scene, whole.settings), resumed);
  EXPECT_EQ(a.histories, 10240u);
}

TEST(Checkpoint, AnRqmcRunExtendedFromItsCheckpointEqualsOneRunThatFar) {
  // The randomizations' sums travel with the state: errors resume bit for bit too.
  const Override rqmc{"simulation.sampler", "rqmc"};
  Job first = make_job({{"simulation.histories", "10240"}, rqmc});
  run_saving(first);
  ASSERT_TRUE(first.saved);
  Job more = make_job({{"simulation.histories", "20000"}, rqmc});
  more.settings.resume = &*first.saved;
  const RunResult resumed = run_simulation(more.file.scene, more.settings);
  Job whole = make_job({{"simulation.histories", "20000"}, rqmc});
  const RunResult straight = run_simulation(whole.file.scene, whole.settings);
  expect_same_numbers(straight, resumed);
  // Not the independent histories' numbers.
  Job plain = make_job({{"simulation.histories", "20000"}});
  EXPECT_NE(run_simulation(plain.file.scene, plain.settings).detectors[0].pol.mean,
            straight.detectors[0].pol.mean);
}

TEST(Checkpoint, ARunResumedTwiceFromBeforeThePilotsEndEqualsOneStraightRun) {
  // 4,096 histories end inside the 8-chunk pilot: the estimator's balance waits for the
  // pilot's end (not where that run stopped), so 4,096 -> 8,192 -> 16,384 is one run.
  Job first = make_job({{"simulation.histories", "4096"}});
  run_saving(first);
  ASSERT_TRUE(first.saved);
  EXPECT_FALSE(first.saved->balanced);
  Job second = make_job({{"simulation.histories", "8192"}});
  second.settings.resume = &*first.saved;
  run_saving(second);
  ASSERT_TRUE(second.saved);
  Job third = make_job({{"simulation.histories", "16384"}});
  third.settings.resume = &*second.saved;
  const RunResult resumed = run_simulation(third.file.scene, third.settings);
  Job whole = make_job({{"simulation.histories", "16384"}});
  expect_same_numbers(run_simulation(whole.file.scene, whole.settings), resumed);
}

TEST(Checkpoint, AStateWithNonFiniteNumbersIsRefused) {
  Job job = make_job({{"simulation.histories", "2048"}});
  run_saving(job);
  ASSERT_TRUE(job.saved);
  const auto refused = [&](const RunState& state) {
    ByteWriter out;
    state.write(out);
    RunState back(run_layout(job.settings.simulation), run_bins(job.file.scene));
    ByteReader in(out.bytes());
    try {
      back.read(in);
    } catch (const BadBytes&) {
      return true;
    }
    return false;
  };
  EXPECT_FALSE(refused(*job.saved));
  RunState balance = *job.saved;
  balance.balance.assign(balance.total.bins(), 1.0);
  EXPECT_FALSE(refused(balance));
  balance.balance[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(refused(balance));
  RunState score = *job.saved;
  std::vector<double> values(run_layout(job.settings.simulation).size(),
                             std::numeric_limits<double>::quiet_NaN());
  score.total.add(0, values.data());
  EXPECT_TRUE(refused(score));
  RunState time = *job.saved;
  time.seconds = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refused(time));
}

TEST(Checkpoint, ARunInterruptedAtARoundsEndResumesToTheSameTargetAndNumbers) {
  // Interrupted as the pilot round ends (the next round stops before its first chunk),
  // resumed with the same target: the same balance, stop, histories and numbers.
  const std::vector<Override> target = {{"simulation.target_rel_error", "0.001"},
                                        {"simulation.histories", "1e8"}};
  Job whole = make_job(target);
  const RunResult reference = run_simulation(whole.file.scene, whole.settings);
  ASSERT_EQ(reference.stop_reason, StopReason::target_rel_error);
  ASSERT_GT(reference.histories, 8192u);  // past the pilot round

  Job cut = make_job(target);
  std::atomic<bool> stop{false};
  cut.settings.interrupt = &stop;
  cut.settings.progress = [&](const Progress& p) {
    if (p.done > 0 && p.rel_error == p.rel_error) stop = true;  // the first round's end
  };
  const RunResult part = run_saving(cut);
  ASSERT_EQ(part.stop_reason, StopReason::interrupted);
  ASSERT_TRUE(cut.saved);
  EXPECT_LT(part.histories, reference.histories);
  EXPECT_TRUE(cut.saved->balanced);
  EXPECT_EQ(cut.saved->round_merged, 0u);

  Job resumed = make_job(target);
  resumed.settings.resume = &*cut.saved;
  const RunResult r = run_simulation(resumed.file.scene, resumed.settings);
  EXPECT_EQ(r.stop_reason, StopReason::target_rel_error);
  expect_same_numbers(reference, r);
}

TEST(Checkpoint, ARunCutByTheTimeLimitResumesFromTheChunkBeforeTheCut) {
  const std::vector<Override> many = {{"simulation.histories", "2e4"}};
  Job timed = make_job({{"simulation.histories", "2e4"}, {"simulation.time_limit", "0.2"}});
  timed.settings.threads = 1;
  const RunResult part = run_saving(timed);
  ASSERT_EQ(part.stop_reason, StopReason::time_limit) << "the machine did 2e4 in 0.2 s";
  ASSERT_TRUE(timed.saved);
  // A whole number of chunks: the one cut short is not in it.
  EXPECT_EQ(timed.saved->done % 1024, 0u);
  EXPECT_LE(timed.saved->done, part.histories);
  Job resumed = make_job(many);
  resumed.settings.resume = &*timed.saved;
  Job whole = make_job(many);
  expect_same_numbers(run_simulation(whole.file.scene, whole.settings),
                      run_simulation(resumed.file.scene, resumed.settings));
}

// A small finished run's checkpoint on disk, and what it belongs to.
struct Saved {
  fs::path path;
  CheckpointIdentity id{"9.9.9", 42, 1, "complete"};
  Job run = make_job({{"simulation.histories", "3000"}});
  Saved() : path(fs::temp_directory_path() / ("stokeslux_ckpt_" + std::to_string(getpid()))) {
    run_saving(run);
    write_checkpoint(path.string(), id, *run.saved);
  }
  ~Saved() { fs::remove(path); }
  RunState blank() const {
    return RunState(run_layout(run.settings.simulation), run_bins(run.file.scene));
  }
  std::string refusal(const CheckpointIdentity& other) const {
    RunState s = blank();
    try {
      read_checkpoint(path.string(), other, s);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "";
  }
  std::vector<char> bytes() const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void rewrite(const std::vector<char>& b) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
};

TEST(Checkpoint, ReadsBackBitIdentical) {
  const Saved s;
  RunState back = s.blank();
  read_checkpoint(s.path.string(), s.id, back);
  ByteWriter a, b;
  s.run.saved->write(a);
  back.write(b);
  EXPECT_EQ(a.bytes(), b.bytes());
  EXPECT_EQ(back.done, 3000u);
  // No temporary file is left beside it.
  for (const auto& e : fs::directory_iterator(s.path.parent_path()))
    EXPECT_EQ(e.path().string().find(s.path.filename().string() + ".tmp"), std::string::npos);
}

TEST(Checkpoint, RefusesAnotherVersionSceneSeedOrEstimator) {
  const Saved s;
  CheckpointIdentity v = s.id, scene = s.id, seed = s.id, est = s.id;
  v.version = "1.0";
  scene.scene = 43;
  seed.seed = 7;
  est.estimator = "backward";
  EXPECT_NE(s.refusal(v).find("written by stokeslux 9.9.9; this is 1.0"), std::string::npos);
  EXPECT_NE(s.refusal(scene).find("another scene"), std::string::npos);
  EXPECT_NE(s.refusal(seed).find("seed 1; this run's seed is 7"), std::string::npos);
  EXPECT_NE(s.refusal(est).find("the complete estimator"), std::string::npos);
  EXPECT_EQ(s.refusal(s.id), "");
}

TEST(Checkpoint, RefusesDamagedFilesAndOthers) {
  const Saved s;
  const std::vector<char> good = s.bytes();
  std::vector<char> cut(good.begin(), good.end() - 10);
  s.rewrite(cut);
  EXPECT_NE(s.refusal(s.id).find("damaged"), std::string::npos);
  std::vector<char> flipped = good;
  flipped[flipped.size() - 100] ^= 0x10;
  s.rewrite(flipped);
  EXPECT_NE(s.refusal(s.id).find("checksum"), std::string::npos);
  s.rewrite({'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_NE(s.refusal(s.id).find("not a stokeslux checkpoint"), std::string::npos);
  s.rewrite({});
  EXPECT_NE(s.refusal(s.id).find("not a stokeslux checkpoint"), std::string::npos);
  // The same run's file, read for a scene of other bins.
  s.rewrite(good);
  Job other = make_job({{"detectors.2.nx", "4"}});
  RunState wrong(run_layout(other.settings.simulation), run_bins(other.file.scene));
  EXPECT_THROW(read_checkpoint(s.path.string(), s.id, wrong), CheckpointError);
  EXPECT_THROW(read_checkpoint("/nonexistent/x.ckpt", s.id, wrong), CheckpointError);
  RunState blank = s.blank();
  EXPECT_THROW(read_checkpoint(fs::temp_directory_path().string(), s.id, blank), CheckpointError);
  // A FIFO is refused before it is opened (opening one blocks until a writer comes).
  const fs::path fifo = fs::temp_directory_path() / "stokeslux_checkpoint_fifo";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  try {
    read_checkpoint(fifo.string(), s.id, blank);
    ADD_FAILURE() << "no error";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  fs::remove(fifo);
}

TEST(Checkpoint, EveryTruncationOfACheckpointIsRefusedCleanly) {
  const Saved s;
  const std::vector<char> good = s.bytes();
  for (std::size_t n = 0; n < good.size(); n += 37) {
    s.rewrite(std::vector<char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n)));
    EXPECT_NE(s.refusal(s.id), "") << n;
  }
}

// What survives the checksum is parsed with every length and value checked: a state's
// bytes with any byte changed are read back or refused, never read past or trusted into
// a crash (the sanitizer build runs this too).
TEST(Checkpoint, ChangedBytesOfAStateAreReadOrRefusedCleanly) {
  const Saved s;
  ByteWriter good;
  s.run.saved->write(good);
  std::vector<std::uint8_t> bytes = good.bytes();
  Rng rng(7, 0);
  int refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> b = bytes;
    const auto at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(b.size()));
    b[at] = static_cast<std::uint8_t>(rng.uniform() * 256);
    if (trial % 3 == 0) b.resize(static_cast<std::size_t>(rng.uniform() * b.size()));
    RunState back = s.blank();
    ByteReader in(b);
    try {
      back.read(in);
    } catch (const BadBytes&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 1000);
}

}  // namespace
}  // namespace stokeslux
