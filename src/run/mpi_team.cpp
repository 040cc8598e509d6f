// The ranks of an MPI job (OpenMPI). Messages of any size go in pieces of at most 1 GiB
// (MPI counts are ints), the size first. Every call comes from one thread at a time: the
// runner calls from its merge lock or between rounds, hence MPI_THREAD_SERIALIZED.
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "run/team.h"

namespace stokeslux {

namespace {

constexpr int kSizeTag = 1, kDataTag = 2;
constexpr std::size_t kPiece = std::size_t(1) << 30;

// MPI's blocking calls spin on a core while they wait; a rank's sends and the root's
// receives wait for chunks that take tens of milliseconds or more to trace, on threads
// beside the tracing ones: they test now and then instead, leaving the core to them.
void wait_gently(MPI_Request& request) {
  int done = 0;
  for (int tries = 0;; ++tries) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(tries < 50 ? 20 : 200));
  }
}

// The launcher's variables: set for every rank mpirun (or srun with PMI/PMIx) starts.
bool started_by_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

class MpiTeam : public Team {
 public:
  MpiTeam(int& argc, char**& argv) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error(
          "the MPI library cannot serve calls from several threads "
          "(MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &local_);
    MPI_Comm_free(&node);
  }
  ~MpiTeam() override {
    // No rank leaves before the root has written its files: mpirun ends the whole job as
    // soon as one rank exits with a status other than 0 (an interrupted run's 130).
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int ranks_on_this_machine() const override { return local_; }

  void broadcast(std::vector<std::uint8_t>& bytes) override {
    std::uint64_t n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    bytes.resize(n);
    for (std::size_t at = 0; at < n; at += kPiece)
      MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_BYTE, 0,
                MPI_COMM_WORLD);
  }
  void max_all(std::vector<std::int64_t>& values) override {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T,
                  MPI_MAX, MPI_COMM_WORLD);
  }
  void send_to_root(const std::vector<std::uint8_t>& bytes) override {
    std::uint64_t n = bytes.size();
    MPI_Request r;
    MPI_Isend(&n, 1, MPI_UINT64_T, 0, kSizeTag, MPI_COMM_WORLD, &r);
    wait_gently(r);
    for (std::size_t at = 0; at < n; at += kPiece) {
      MPI_Isend(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_BYTE, 0,
                kDataTag, MPI_COMM_WORLD, &r);
      wait_gently(r);
    }
  }
  void receive_from(int from, std::vector<std::uint8_t>& bytes) override {
    std::uint64_t n = 0;
    MPI_Request r;
    MPI_Irecv(&n, 1, MPI_UINT64_T, from, kSizeTag, MPI_COMM_WORLD, &r);
    wait_gently(r);
    bytes.resize(n);
    for (std::size_t at = 0; at < n; at += kPiece) {
      MPI_Irecv(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_BYTE, from,
                kDataTag, MPI_COMM_WORLD, &r);
      wait_gently(r);
    }
  }
  [[noreturn]] void abort(int status) override {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::_Exit(status);
  }

 private:
  int rank_ = 0, size_ = 1, local_ = 1;
};

}  // namespace

std::unique_ptr<Team> join_mpi_job(int& argc, char**& argv) {
  if (!started_by_launcher()) return nullptr;
  return std::make_unique<MpiTeam>(argc, argv);
}

bool built_with_mpi() {
  return true;
}

}  // namespace stokeslux
