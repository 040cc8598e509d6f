#pragma once
// Random numbers. Each Monte Carlo history gets its own stream derived from
// (seed, history index), so results do not depend on how histories are spread over
// threads. The generator is xoshiro256** (Blackman and Vigna), seeded through SplitMix64;
// both are a few lines, far cheaper to seed per history than std::mt19937, and the
// standard library has no counter-based or cheaply splittable generator.

#include <array>
#include <cstdint>

namespace stokeslux {

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    x = splitmix64(x) ^ stream;
    for (auto& w : s_)
      w = splitmix64(x);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  // A stream of its own for `key` (a detector's), seeded from this generator's state and
  // the key without advancing it: what a history draws for one detector then depends on
  // the history and that detector only, not on the other detectors or their order.
  Rng derived(std::uint64_t key) const {
    std::uint64_t x = s_[0] ^ rotl(s_[1], 17) ^ rotl(s_[2], 31) ^ rotl(s_[3], 47);
    return Rng(splitmix64(x), key);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  std::uint64_t s_[4];
};

// Several uniform numbers for one call, drawn in a sequenced order: f(rng.uniform(),
// rng.uniform()) would leave the order to the compiler (g++ draws the last argument
// first, clang the first). These draw the last one first, as every g++ build of stokeslux
// has, so the streams and results stay what they were, whatever the compiler.
inline std::array<double, 2> draw2(Rng& rng) {
  const double b = rng.uniform();
  const double a = rng.uniform();
  return {a, b};
}
inline std::array<double, 3> draw3(Rng& rng) {
  const double c = rng.uniform();
  const double b = rng.uniform();
  const double a = rng.uniform();
  return {a, b, c};
}

}  // namespace stokeslux
