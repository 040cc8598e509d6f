#pragma once
// Runs one of the plotting scripts in tools/ with a Python that has matplotlib: Debian's
// own interpreter first (a pyenv or venv python on PATH usually lacks python3-matplotlib),
// unless STOKESLUX_PYTHON names one. An installed stokeslux runs the scripts installed
// beside it (PREFIX/share/stokeslux/tools), a built one those of its source tree.

#include <string>
#include <vector>

namespace stokeslux {

// Returns false (after a message on stderr) if the script failed.
bool run_python_tool(const std::string& script, const std::vector<std::string>& args);

}  // namespace stokeslux
