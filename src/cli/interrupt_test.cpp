// SIGINT and SIGTERM during a run (cli/interrupt.h): the results so far are written,
// marked interrupted, with the shell's exit status 128 + signal; a second SIGINT quits at
// once and writes nothing.
#include "cli/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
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

// Runs `stokeslux ARGS` and sends each signal after its delay (seconds since the start).
Ended run_and_signal(const std::string& args, const std::vector<std::pair<double, int>>& signals) {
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

}  // namespace
