#include "cli/mpi_job.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include <fmt/format.h>

#include "cli/usage_error.h"
#include "core/bytes.h"
#include "io/yaml_reader.h"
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

void agree_with_root(const RankFields& fields) {
  Team& team = job_team();
  if (team.size() == 1) return;
  ByteWriter out;
  if (team.root()) {
    out.put<std::uint64_t>(fields.size());
    for (const auto& [name, value] : fields) {
      out.put_string(name);
      out.put_string(value);
    }
  }
  std::vector<std::uint8_t> bytes = out.bytes();
  team.broadcast(bytes);
  agree_on([&] {
    if (team.root()) return;
    ByteReader in(bytes);
    RankFields root;
    try {
      const auto n = in.get<std::uint64_t>();
      for (std::uint64_t i = 0; i < n && i < 1000; ++i) {
        std::string name = in.get_string(1 << 20);
        root.emplace_back(std::move(name), in.get_string(1 << 20));
      }
    } catch (const BadBytes&) {
      throw UsageError("the ranks do not agree: rank 0's settings could not be read");
    }
    for (std::size_t i = 0; i < std::max(root.size(), fields.size()); ++i) {
      const std::string name = i < fields.size() ? fields[i].first : root[i].first;
      const std::string mine = i < fields.size() ? fields[i].second : "(none)";
      const std::string theirs = i < root.size() ? root[i].second : "(none)";
      if (i >= root.size() || i >= fields.size() || root[i] != fields[i])
        throw UsageError(fmt::format(
            "the ranks do not agree on {}: {} on rank {}, {} on rank 0 (every rank must run "
            "the same scene, files and settings)",
            name, shortened(mine), team.rank(), shortened(theirs)));
    }
  });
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
