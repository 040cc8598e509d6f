// A build without MPI: every process runs alone (mpirun would start copies that each do
// the whole run, so main refuses it: see built_with_mpi).
#include "run/team.h"

namespace stokeslux {

std::unique_ptr<Team> join_mpi_job(int& argc, char**& argv) {
  (void)argc, (void)argv;
  return nullptr;
}

bool built_with_mpi() {
  return false;
}

}  // namespace stokeslux
