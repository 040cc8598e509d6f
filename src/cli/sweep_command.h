#pragma once
// `stokeslux sweep SCENE --param KEY=V1,V2,... [--out DIR]`: one run per value of a scene
// key; writes table.md, sweep.csv, sweep.json and sweep.png (tools/plot_sweep.py) into DIR.

#include <CLI/CLI.hpp>

namespace stokeslux {

void add_sweep_command(CLI::App& app, int& status);

}  // namespace stokeslux
