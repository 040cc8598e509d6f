#include "cli/python_tool.h"

#include <cstdlib>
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
  std::string cmd = fmt::format("{} {}", shell_quote(python),
                                shell_quote(fmt::format("{}/{}", tools_dir(), script)));
  for (const std::string& a : args)
    cmd.append(" ").append(shell_quote(a));
  if (std::system(cmd.c_str()) == 0) return true;
  fmt::print(stderr, "stokeslux: error: {} failed ({})\n", script, cmd);
  return false;
}

}  // namespace stokeslux
