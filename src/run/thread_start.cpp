#include "run/thread_start.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include <fmt/format.h>

namespace stokeslux {

void check_threads_can_start(int n) {
  // A number that started once starts again (a sweep's runs, a camera after the histories):
  // only a larger one is tried.
  static std::atomic<int> known_to_start{1};
  if (n <= known_to_start.load()) return;
  std::mutex lock;
  std::condition_variable released;
  bool go = false;
  std::vector<std::thread> started;
  std::string why;
  try {
    started.reserve(static_cast<std::size_t>(n > 1 ? n - 1 : 0));
    for (int i = 1; i < n; ++i)
      started.emplace_back([&] {
        std::unique_lock<std::mutex> hold(lock);
        released.wait(hold, [&] { return go; });
      });
  } catch (const std::system_error& e) {
    why = e.what();
  } catch (const std::bad_alloc&) {
    why = "out of memory";
  }
  {
    const std::lock_guard<std::mutex> hold(lock);
    go = true;
  }
  released.notify_all();
  const int could = static_cast<int>(started.size()) + 1;
  for (std::thread& t : started)
    t.join();
  if (why.empty()) {
    for (int known = known_to_start.load();
         n > known && !known_to_start.compare_exchange_weak(known, n);) {
    }
    return;
  }
  throw ThreadsUnavailable(fmt::format(
      "{} worker threads cannot start here: only {} can ({}: the address-space or process "
      "limits allow no more); ask for fewer (--threads)",
      n, could, why));
}

}  // namespace stokeslux
