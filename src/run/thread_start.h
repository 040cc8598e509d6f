#pragma once
// Whether a run's worker threads can be started: OpenMP (libgomp) ends the whole process
// (exit 1, a Python host with it) when it cannot create a thread, as under an address-space
// limit (ulimit -v) with --threads 1000. The threads are tried first, as plain threads
// of the same stack size, and released: a number that cannot start is an error the caller
// reports, before anything is traced.

#include <stdexcept>

namespace stokeslux {

struct ThreadsUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws ThreadsUnavailable (naming how many could start, and why not more) unless `n`
// threads (this one and n - 1 more) can run at once. Tried once per process for the
// largest number that started.
void check_threads_can_start(int n);

}  // namespace stokeslux
