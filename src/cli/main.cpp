// The `stokeslux` command: one subcommand per job (DESIGN.md, command line).

#include <cstdio>
#include <exception>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/check_command.h"
#include "cli/fresnel_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cli/usage_error.h"
#include "run/runner.h"

int main(int argc, char** argv) {
  using namespace stokeslux;
  CLI::App app{"stokeslux: polarized lighting calculations by Monte Carlo local estimates"};
  app.require_subcommand(1);
  int status = 0;
  add_run_command(app, status);
  add_sweep_command(app, status);
  add_fresnel_command(app, status);
  add_check_command(app, status);
  try {
    // CLI11 would say only "A subcommand is required" for a misspelt one.
    if (argc > 1 && argv[1][0] != '-') {
      std::string names;
      bool known = false;
      for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        known = known || sub->get_name() == argv[1];
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known)
        throw UsageError(fmt::format("unknown command '{}' (the commands: {})", argv[1], names));
    }
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0 in CLI11.
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsageErrorStatus;
  } catch (const UsageError& e) {
    fmt::print(stderr, "stokeslux: error: {}\n", e.what());
    return kUsageErrorStatus;
  } catch (const NonFiniteScore& e) {
    fmt::print(stderr, "stokeslux: error: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "stokeslux: internal error: {}\n", e.what());
    return 1;
  }
  return status;
}
