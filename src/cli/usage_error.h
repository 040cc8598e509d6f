#pragma once
// Errors in what the user typed. Every command reports them the same way: the message on
// stderr and exit status 2.

#include <stdexcept>

namespace stokeslux {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kUsageErrorStatus = 2;

}  // namespace stokeslux
