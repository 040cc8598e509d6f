#pragma once
// `stokeslux run SCENE [--out FILE.json] [--set KEY=VALUE]... [--histories N] [--seed S]
// [--threads T]`: simulate a scene, print the table, optionally write the results JSON.

#include <CLI/CLI.hpp>

namespace stokeslux {

void add_run_command(CLI::App& app, int& status);

}  // namespace stokeslux
