#include "cli/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <vector>

#include "run/team.h"

namespace stokeslux {

namespace {

// What a handler may touch: lock-free atomics (checked below) and write(2).
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_count{0};
std::atomic<int> g_count_at_writing{-1};  // -1: the run is not writing yet
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

struct sigaction g_old_int, g_old_term;

void on_signal(int sig) {
  ++g_count;
  if (g_interrupted.load()) {
    constexpr char kNow[] = "\nstokeslux: interrupted again: quitting without writing\n";
    [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, kNow, sizeof kNow - 1);
    _exit(128 + sig);
  }
  if (!g_interrupted.exchange(true)) {
    g_signal = sig;
    constexpr char kSoon[] =
        "\nstokeslux: interrupted: stopping at the next chunk of histories and writing the "
        "results so far (Ctrl-C again quits at once without writing)\n";
    constexpr char kWriting[] =
        "\nstokeslux: interrupted while writing the outputs: none of them is published\n";
    const bool writing = g_count_at_writing.load() >= 0;
    [[maybe_unused]] const ssize_t n = writing ? write(STDERR_FILENO, kWriting, sizeof kWriting - 1)
                                               : write(STDERR_FILENO, kSoon, sizeof kSoon - 1);
  }
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted = false;
  g_signal = 0;
  g_count = 0;
  g_count_at_writing = -1;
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

int signals_received() {
  return g_count.load();
}

void InterruptGuard::begin_writing() const {
  g_count_at_writing = g_count.load();
}

bool InterruptGuard::interrupted_while_writing() const {
  const int at = g_count_at_writing.load();
  return at >= 0 && g_count.load() > at;
}

void InterruptGuard::agree_on_signal(Team& team) const {
  std::vector<std::int64_t> sig = {g_signal.load()};
  team.max_all(sig);
  if (g_signal.load() == 0) g_signal = static_cast<int>(sig[0]);
}

int InterruptGuard::signal() const {
  return g_signal.load();
}

}  // namespace stokeslux
