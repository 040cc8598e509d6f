#include "cli/interrupt.h"

#include <signal.h>
#include <unistd.h>

namespace stokeslux {

namespace {

// What a handler may touch: lock-free atomics (checked below) and write(2).
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

struct sigaction g_old_int, g_old_term;

void on_signal(int sig) {
  if (g_interrupted.load() && sig == SIGINT) {
    constexpr char kNow[] = "\nstokeslux: interrupted again: quitting without writing\n";
    [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kNow, sizeof kNow - 1);
    _exit(128 + SIGINT);
  }
  if (!g_interrupted.exchange(true)) {
    g_signal = sig;
    constexpr char kSoon[] =
        "\nstokeslux: interrupted: stopping at the next chunk of histories and writing the "
        "results so far (Ctrl-C again quits at once without writing)\n";
    [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kSoon, sizeof kSoon - 1);
  }
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted = false;
  g_signal = 0;
  struct sigaction sa = {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() const {
  return &g_interrupted;
}

int InterruptGuard::signal() const {
  return g_signal.load();
}

}  // namespace stokeslux
