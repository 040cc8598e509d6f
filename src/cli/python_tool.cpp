#include "cli/python_tool.h"

#include "cli/interrupt.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

namespace stokeslux {

namespace {

std::string shell_quote(const std::string& s) {
  std::string q(1, '\'');
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

// The plotting scripts: where `cmake --install` put them beside this executable
// (PREFIX/bin/../share/stokeslux/tools), else the source tree's tools/ it was built from.
std::string tools_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "stokeslux" / "tools";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return STOKESLUX_TOOLS_DIR;
}

}  // namespace

bool run_python_tool(const std::string& script, const std::vector<std::string>& args) {
  const char* env = std::getenv("STOKESLUX_PYTHON");
  const std::string python =
      env ? env : (std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  std::vector<std::string> words = {python, fmt::format("{}/{}", tools_dir(), script)};
  words.insert(words.end(), args.begin(), args.end());
  std::string cmd;  // for the message
  for (const std::string& w : words)
    cmd.append(cmd.empty() ? "" : " ").append(shell_quote(w));
  std::vector<char*> argv;
  for (std::string& w : words)
    argv.push_back(w.data());
  argv.push_back(nullptr);
  // Not std::system: it ignores SIGINT while it waits, so a Ctrl-C while plotting was lost.
  // The tool runs beside us; a signal to us (counted by cli/interrupt.h) stops it.
  const int signals = signals_received();
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    fmt::print(stderr, "stokeslux: error: {} failed to start: {} ({})\n", script,
               std::strerror(spawned), cmd);
    return false;
  }
  int status = 0;
  bool stopped = false;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      status = -1;
      break;
    }
    if (!stopped && signals_received() != signals) {
      ::kill(pid, SIGTERM);
      stopped = true;
    }
    ::usleep(20000);
  }
  // Stopped by us, or ended by the same Ctrl-C (the terminal sends it to both): the
  // signal's message is said, and the caller drops the outputs.
  if (stopped || signals_received() != signals) return false;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  fmt::print(stderr, "stokeslux: error: {} failed ({})\n", script, cmd);
  return false;
}

}  // namespace stokeslux
