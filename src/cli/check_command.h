#pragma once
// `stokeslux check SCENE [--out DIR]`: reads and validates a scene without running it,
// prints its extent, counts, the luminaire report and every warning, and writes a top and
// a side view (DIR/SCENE_top.png, DIR/SCENE_side.png, drawn by tools/plot_scene.py).

#include <CLI/CLI.hpp>

namespace stokeslux {

void add_check_command(CLI::App& app, int& status);

}  // namespace stokeslux
