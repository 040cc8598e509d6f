// SIGINT and SIGTERM during a run (cli/interrupt.h): the results so far are written,
// marked interrupted, with the shell's exit status 128 + signal; a second SIGINT quits at
// once and writes nothing.
#include "cli/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Ended {
  int status = -1;  // the exit status; -1 if killed by a signal it did not handle
  std::string output;
};

// Runs `stokeslux ARGS` and sends each signal after its delay (seconds since the start,
// or, given `after`, since that file appeared).
Ended run_and_signal(const std::string& args, const std::vector<std::pair<double, int>>& signals,
                     const fs::path& after = {}) {
  static int runs = 0;
  const fs::path log =
      fs::temp_directory_path() /
      ("stokeslux_interrupt_" + std::to_string(getpid()) + "_" + std::to_string(++runs) + ".log");
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd =
        "exec " + std::string(STOKESLUX_EXE) + " " + args + " > " + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  if (!after.empty())
    for (int waited = 0; !fs::exists(after) && waited < 60000; waited += 5)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [at, sig] : signals) {
    std::this_thread::sleep_until(start + std::chrono::duration<double>(at));
    kill(pid, sig);
  }
  int raw = 0;
  waitpid(pid, &raw, 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text.str()};
}

const std::string kRoom = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room.yaml";

void expect_interrupted_results(const fs::path& out, const Ended& e) {
  ASSERT_TRUE(fs::exists(out)) << e.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["stop_reason"], "interrupted");
  const double n = j["histories"];
  EXPECT_GT(n, 0);
  EXPECT_LT(n, 1e9);
  for (const auto& d : j["detectors"]) {
    EXPECT_GT(d["E_pol"].get<double>(), 0) << d["name"];
    EXPECT_GT(d["E_pol_err"].get<double>(), 0) << d["name"];
  }
  EXPECT_NE(e.output.find("interrupted after"), std::string::npos) << e.output;
}

// One signal 1.5 s into a run of 10^9 histories: the run's exit status and its JSON.
void expect_one_signal_writes_results(int sig, int status, const std::string& name) {
  const fs::path out = fs::temp_directory_path() / ("stokeslux_" + name + ".json");
  fs::remove(out);
  const Ended e = run_and_signal(
      "run " + kRoom + " --histories 1e9 --threads 2 -q --out " + out.string(), {{1.5, sig}});
  EXPECT_EQ(e.status, status) << e.output;
  expect_interrupted_results(out, e);
  fs::remove(out);
}

TEST(Interrupt, SigintWritesTheResultsSoFarAndExits130) {
  expect_one_signal_writes_results(SIGINT, 130, "sigint");
}

TEST(Interrupt, SigtermWritesTheResultsSoFarAndExits143) {
  expect_one_signal_writes_results(SIGTERM, 143, "sigterm");
}

// A second SIGINT while the first waits for the chunks in flight (seconds each here: a
// 40 x 40 grid of backward walks) quits at once: no file.
TEST(Interrupt, ASecondSigintQuitsWithoutWriting) {
  const fs::path out = fs::temp_directory_path() / "stokeslux_sigint2.json";
  fs::remove(out);
  const Ended e = run_and_signal(
      "run " + kRoom +
          " --histories 1e9 --threads 2 -q --set simulation.estimator=backward "
          "'detectors.8={type: grid, name: g, corner: [0.1, 0.1, 0.01], u: [0.8, 0, 0], "
          "v: [0, 0.8, 0], nx: 40, ny: 40}' --out " +
          out.string(),
      {{1.5, SIGINT}, {1.8, SIGINT}});
  EXPECT_EQ(e.status, 130) << e.output;
  EXPECT_NE(e.output.find("interrupted again"), std::string::npos) << e.output;
  EXPECT_FALSE(fs::exists(out)) << e.output;
  fs::remove(out);
}

// The values of two results files that are not clocks or the machine's layout, where
// they differ ("" where none does).
std::string differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& at) {
  static const std::vector<std::string> machine = {
      "seconds", "threads",   "ranks",        "histories_per_second",
      "FOM",     "FOM_trend", "FOM_trend_ok", "passed"};
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (std::find(machine.begin(), machine.end(), key) != machine.end()) continue;
      if (!b.contains(key)) return at + "." + key + " missing";
      const std::string d = differences(value, b[key], at + "." + key);
      if (!d.empty()) return d;
    }
    return a.size() == b.size() ? "" : at + ": other keys";
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return at + ": other lengths";
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string d = differences(a[i], b[i], at + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// SIGINT with --checkpoint, then --resume: the numbers of a run never interrupted; and a
// checkpoint is refused by another scene.
TEST(Interrupt, ARunResumedFromItsCheckpointEndsAsOneNeverInterrupted) {
  const fs::path dir = fs::temp_directory_path() / ("stokeslux_resume_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string run = "run " + kRoom + " --histories 20000 --threads 2 -q ";
  ASSERT_EQ(std::system((std::string(STOKESLUX_EXE) + " " + run + "--out " +
                         (dir / "full.json").string() + " 2>/dev/null")
                            .c_str()),
            0);
  const std::string ck = (dir / "run.ckpt").string();
  // SIGINT once the pilot round's checkpoint is written (every round's: --checkpoint-every
  // 0), whatever the machine's speed: 11,808 histories are left then.
  const Ended e = run_and_signal(run + "--out " + (dir / "part.json").string() + " --checkpoint " +
                                     ck + " --checkpoint-every 0",
                                 {{0, SIGINT}}, ck);
  EXPECT_EQ(e.status, 130) << e.output;
  expect_interrupted_results(dir / "part.json", e);
  EXPECT_NE(e.output.find("go on with --resume " + ck), std::string::npos) << e.output;
  const Ended resumed =
      run_and_signal(run + "--out " + (dir / "resumed.json").string() + " --resume " + ck, {});
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(differences(read_json(dir / "full.json"), read_json(dir / "resumed.json"), ""), "");
  EXPECT_LT(read_json(dir / "part.json")["histories"].get<double>(), 20000);

  const std::string paint = std::string(STOKESLUX_SOURCE_DIR) + "/examples/paper_room_paint.yaml";
  const Ended other = run_and_signal(
      "run " + paint + " -q --out " + (dir / "other.json").string() + " --resume " + ck, {});
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("a checkpoint of another scene"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(dir / "other.json"));
  fs::remove_all(dir);
}

}  // namespace
