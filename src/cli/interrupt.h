#pragma once
// SIGINT and SIGTERM during a run: the first stops the run at the next chunk of histories
// (the results so far are printed and written, marked stop_reason: interrupted, and the
// command exits with 128 + the signal: 130 for SIGINT, 143 for SIGTERM); a second SIGINT
// ends the process at once, writing nothing.

#include <atomic>

namespace stokeslux {

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers
  ~InterruptGuard();  // restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // For RunSettings::interrupt.
  const std::atomic<bool>* flag() const;
  // The signal that set the flag (0: none).
  int signal() const;
  // 128 + signal(), the shell's convention for a process ended by a signal.
  int exit_status() const { return 128 + signal(); }
};

}  // namespace stokeslux
