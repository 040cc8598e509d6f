#include "cli/mpi_job.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>

#include <fmt/format.h>

#include "cli/usage_error.h"
#include "run/checkpoint.h"
#include "run/runner.h"

namespace stokeslux {

namespace {

std::unique_ptr<Team>& mpi_team() {
  static std::unique_ptr<Team> team;
  return team;
}
int real_stderr = 2;

int status_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const UsageError&) {
    return kUsageErrorStatus;
  } catch (const CheckpointError&) {
    return kUsageErrorStatus;
  } catch (const OtherRankFailed& f) {
    return f.status;
  } catch (...) {
    return 1;
  }
}

}  // namespace

void start_job(int& argc, char**& argv) {
  mpi_team() = join_mpi_job(argc, argv);
  if (!mpi_team()) {
    // mpirun without MPI in the build: N copies would each do the whole run and write the
    // same files.
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (size && std::atoi(size) > 1)
      throw UsageError(
          "this stokeslux was built without MPI: run it without mpirun, or install Debian's "
          "libopenmpi-dev and build it again");
    return;
  }
  if (!mpi_team()->root()) {
    real_stderr = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::close(null);
    }
  }
}

void end_job() {
  mpi_team().reset();
}

Team& job_team() {
  return mpi_team() ? *mpi_team() : solo_team();
}

void agree_on(const std::function<void()>& setup) {
  std::exception_ptr error;
  try {
    setup();
  } catch (...) {
    error = std::current_exception();
  }
  Team& team = job_team();
  if (team.size() == 1) {
    if (error) std::rethrow_exception(error);
    return;
  }
  int status = 0;
  const int first = team.first_failure(error ? status_of(error) : 0, status);
  if (first < 0) return;
  if (first != team.rank()) throw OtherRankFailed{status};
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    throw AgreedError(status, e.what());
  } catch (...) {
    throw AgreedError(status, "an unknown error");
  }
}

void print_error(const std::string& text) {
  const Team& team = job_team();
  const std::string line =
      team.root() ? text : fmt::format("(rank {} of {}) {}", team.rank(), team.size(), text);
  if (::write(real_stderr, line.data(), line.size()) < 0) {
    // Nowhere left to say it.
  }
}

}  // namespace stokeslux
