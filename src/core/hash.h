#pragma once
// FNV-1a, 64 bits: a detector's stream key from its name, a checkpoint's fingerprint of
// the scene and its payload. Not cryptographic: it tells files apart, it does not guard
// against forgery.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace stokeslux {

class Fnv1a {
 public:
  Fnv1a& add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i)
      h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
    return *this;
  }
  Fnv1a& add(std::string_view s) { return add(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace stokeslux
