#pragma once
// The command line in an MPI job (mpirun -n N stokeslux run ...): every rank runs the same
// command; the root (rank 0) alone prints and writes files, the other ranks' stdout and
// stderr go to /dev/null (they would repeat the root's). An error only some ranks meet
// before the run begins (a file one machine cannot read) is agreed on, so that every rank
// ends with one message and the same status instead of waiting for the others forever;
// an error met by one rank alone later ends the job (MPI_Abort).

#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "run/team.h"

namespace stokeslux {

// In main, before the command: joins the MPI job where mpirun started this process.
// UsageError where it is an MPI job but this build has no MPI.
void start_job(int& argc, char**& argv);
// Waits for every rank (after the root has written) and leaves the job.
void end_job();
// This process's team: the MPI job's, or this process alone.
Team& job_team();

// Thrown on the ranks that agree to another rank's error: exit with `status`, silently.
struct OtherRankFailed {
  int status = 1;
};

// The error of the lowest rank that met one in agree_on: printed by that rank alone.
struct AgreedError : std::runtime_error {
  AgreedError(int s, const std::string& what) : std::runtime_error(what), status(s) {}
  int status;
};

// Collective: runs `setup` on every rank. Where it throws on some rank, the lowest such
// rank throws AgreedError with its message and status (2 for errors in the input, 1 for
// others) and the others throw OtherRankFailed with that status. Alone, `setup`'s own
// error passes through.
void agree_on(const std::function<void()>& setup);

// Collective, after agree_on's setup: every rank's `fields` (a name and its value: the
// scene's fingerprint, the seed, the histories, ...) are compared with the root's. Where a
// rank's differ, the lowest such rank says which field and both values (UsageError, status
// 2 on every rank), before any history is traced: ranks that loaded different scenes or
// were given different settings would merge numbers that do not belong together, or wait
// for one another forever. Alone: nothing.
using RankFields = std::vector<std::pair<std::string, std::string>>;
void agree_with_root(const RankFields& fields);

// An error message on this rank's real stderr (the root's as it is; another rank's with
// its number).
void print_error(const std::string& text);

}  // namespace stokeslux
