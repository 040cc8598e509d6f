#pragma once
// `stokeslux fresnel --ior N [--angle DEG]`: inspect Fresnel reflection for one index.

#include <CLI/CLI.hpp>

namespace stokeslux {

// Registers the subcommand; `status` receives the command's exit status when it runs.
void add_fresnel_command(CLI::App& app, int& status);

}  // namespace stokeslux
