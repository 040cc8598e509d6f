#pragma once
// The processes a run shares its histories with: this one alone (Team itself), or the
// ranks of an MPI job started by mpirun (run/mpi_team.h). A collective is called by every
// rank, in the same order; the root is rank 0, the one that prints and writes.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace stokeslux {

class Team {
 public:
  virtual ~Team() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  bool root() const { return rank() == 0; }
  // The ranks on this rank's machine (its cores are theirs to share).
  virtual int ranks_on_this_machine() const { return 1; }

  // Collective: the root's bytes to every rank.
  virtual void broadcast(std::vector<std::uint8_t>& bytes) { (void)bytes; }
  // Collective: the elementwise maximum over the ranks, on every rank.
  virtual void max_all(std::vector<std::int64_t>& values) { (void)values; }
  // To the root, from another rank; the root receives a rank's messages in the order sent.
  virtual void send_to_root(const std::vector<std::uint8_t>& bytes) {
    (void)bytes;
    throw std::logic_error("send_to_root in a team of one");
  }
  virtual void receive_from(int rank, std::vector<std::uint8_t>& bytes) {
    (void)rank, (void)bytes;
    throw std::logic_error("receive_from in a team of one");
  }
  // Ends every rank at once with `status`: for an error the other ranks cannot learn of
  // at a collective (they would wait for this one forever).
  [[noreturn]] virtual void abort(int status);

  // Collective: each rank's status (0: fine); the lowest rank whose status is not 0, or -1.
  int first_failure(int status, int& its_status);
};

// This process alone.
Team& solo_team();

// The MPI job this process is a rank of, when it was started by mpirun (or srun) and the
// build has MPI; else null. Initializes MPI; the team's destructor waits for every rank
// and finalizes it. std::runtime_error where MPI cannot serve (no thread support).
std::unique_ptr<Team> join_mpi_job(int& argc, char**& argv);

// Whether this build can run under mpirun.
bool built_with_mpi();

}  // namespace stokeslux
