#pragma once
// Runs the real `stokeslux` executable for the command-line tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace stokeslux::testing {

struct CommandResult {
  int status;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_stokeslux(const std::string& args) {
  const std::string cmd = std::string(STOKESLUX_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe.get()))
    out.append(buf.data(), n);
  const int raw = pclose(pipe.release());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

}  // namespace stokeslux::testing
