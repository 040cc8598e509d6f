#pragma once
// SIGINT and SIGTERM during a run: the first stops the run at the next chunk of histories
// (the results so far are printed and written, marked stop_reason: interrupted, and the
// command exits with 128 + the signal: 130 for SIGINT, 143 for SIGTERM); a second signal
// ends the process at once, writing nothing. A first signal after the run, while the
// outputs are written, drops them all: nothing is published (io/output_file.h).

#include <atomic>

namespace stokeslux {

class Team;

// SIGINTs and SIGTERMs received since the guard was made: the output phase compares it
// with its count at the run's end; a plotting tool is stopped when it grows.
int signals_received();

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // For RunSettings::interrupt.
  const std::atomic<bool>* flag() const;
  // The run is over and its outputs are being written: a first signal from now on drops
  // them (interrupted_while_writing() says so) instead of stopping the run.
  void begin_writing() const;
  bool interrupted_while_writing() const;
  // Collective in an MPI job, once the run has stopped on every rank: the signal one rank
  // got becomes every rank's (so all exit 128 + it, not 128 where none came).
  void agree_on_signal(Team& team) const;
  // The signal that set the flag (0: none).
  int signal() const;
  // 128 + signal(), the shell's convention for a process ended by a signal.
  int exit_status() const { return 128 + signal(); }
};

}  // namespace stokeslux
