// The `stokeslux` command: one subcommand per job (docs/commands.md).

#include <cstdio>
#include <exception>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/check_command.h"
#include "cli/fresnel_command.h"
#include "cli/mpi_job.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cli/usage_error.h"
#include "run/checkpoint.h"
#include "run/runner.h"

int main(int argc, char** argv) {
  using namespace stokeslux;
  CLI::App app{"stokeslux: polarized lighting calculations by Monte Carlo local estimates"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("stokeslux {}", program_version()));
  int status = 0;
  add_run_command(app, status);
  add_sweep_command(app, status);
  add_fresnel_command(app, status);
  add_check_command(app, status);
  // Every return leaves the MPI job (after the root has written); an abort does not.
  struct Leave {
    ~Leave() { end_job(); }
  } leave;
  const auto say = [](const std::string& text) {
    // An error every rank meets alike is the root's to say.
    if (job_team().root()) fmt::print(stderr, "{}", text);
  };
  try {
    start_job(argc, argv);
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
    // Only run and sweep share their work between MPI ranks: the others would do it N
    // times over (and write the same files at once).
    if (job_team().size() > 1 && argc > 1 && std::string(argv[1]) != "run" &&
        std::string(argv[1]) != "sweep")
      throw UsageError(fmt::format("'{}' does not run under mpirun (run and sweep do)", argv[1]));
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0 in CLI11.
    const int code = app.exit(e);
    return code == 0 ? 0 : kUsageErrorStatus;
  } catch (const UsageError& e) {
    // Before the run (alike on every rank), or the root's output after it.
    say(fmt::format("stokeslux: error: {}\n", e.what()));
    return kUsageErrorStatus;
  } catch (const NonFiniteScore& e) {
    say(fmt::format("stokeslux: error: {}\n", e.what()));
    return 1;
  } catch (const OtherRankFailed& e) {
    return e.status;
  } catch (const AgreedError& e) {
    print_error(fmt::format("stokeslux: error: {}\n", e.what()));
    return e.status;
  } catch (const std::exception& e) {
    print_error(fmt::format("stokeslux: internal error: {}\n", e.what()));
    // The other ranks would wait for this one at the next collective.
    if (job_team().size() > 1) job_team().abort(1);
    return 1;
  }
  return status;
}
