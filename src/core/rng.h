#pragma once
// Random numbers. Each Monte Carlo history gets its own stream derived from
// (seed, history index), so results do not depend on how histories are spread over
// threads. The generator is xoshiro256** (Blackman and Vigna), seeded through SplitMix64;
// both are a few lines, far cheaper to seed per history than std::mt19937, and the
// standard library has no counter-based or cheaply splittable generator.
//
// Randomized quasi-Monte Carlo (simulation.sampler: rqmc): a history's stream can instead
// give its first kPointDims numbers from one point of shuffled, scrambled two-dimensional
// Sobol' sequences (core/sobol.h, with_point), in pairs: draw2 and the pair of draw3 take
// both coordinates of one pair, single draws the next coordinate. Its later numbers come
// from the generator as before. Histories sharing a scramble are then spread evenly over
// each pair (a walk's first direction, its light sample, its first bounces), while each
// history stays exactly uniform: the estimate keeps its mean, only its variance changes.

#include <array>
#include <cstdint>

#include "core/sobol.h"

namespace stokeslux {

// The draws of a stream taken from its Sobol' point (an even number: pairs).
// Measured on a room of six luminaires and 300 grid points (docs/precision.md): errors fall
// with more of a walk's draws up to about 16 (its first two vertices), beyond which the
// points cost more than they gain.
inline constexpr int kPointDims = 16;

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

  // A stream whose first kPointDims draws are point `point` of the Sobol' sequence
  // scrambled by `scramble` (the high 32 bits of each from the point, the low 21 from the
  // generator), the rest the generator's.
  static Rng with_point(std::uint64_t seed, std::uint64_t stream, std::uint32_t point,
                        std::uint64_t scramble) {
    Rng r(seed, stream);
    r.point_ = point;
    r.scramble_ = scramble;
    r.dim_ = 0;
    return r;
  }

  // Whether the next draw comes from the point; then the next draws of a pair begin at its
  // next pair.
  bool on_point() const { return dim_ < kPointDims; }
  void align_to_pair() { dim_ += dim_ & 1; }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() {
    if (dim_ < kPointDims) return point_uniform();
    return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
  }

  // A stream of its own for `key` (a detector's), seeded from this generator's state and
  // the key without advancing it: what a history draws for one detector then depends on
  // the history and that detector only, not on the other detectors or their order.
  // With a point (with_point), the derived stream starts the same point afresh under a
  // scramble of its own: a detector's walks over the histories are a scrambled Sobol'
  // sequence of their own.
  Rng derived(std::uint64_t key) const {
    std::uint64_t x = s_[0] ^ rotl(s_[1], 17) ^ rotl(s_[2], 31) ^ rotl(s_[3], 47);
    Rng r(splitmix64(x), key);
    if (dim_ <= kPointDims) {
      std::uint64_t k = scramble_ ^ rotl(key, 29);
      r.point_ = point_;
      r.scramble_ = splitmix64(k);
      r.dim_ = 0;
    }
    return r;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  // Coordinate dim_ % 2 of the point's pair dim_ / 2, which has a shuffle and scrambles
  // of its own; the pair is made whole at its first coordinate.
  double point_uniform() {
    std::uint32_t bits = second_;
    if (dim_ % 2 == 0) {
      std::uint64_t k =
          scramble_ + 0xD1B54A32D192ED03ULL * static_cast<std::uint64_t>(dim_ / 2 + 1);
      const std::uint64_t shuffle = splitmix64(k), seeds = splitmix64(k), shifts = splitmix64(k);
      const auto [x, y] =
          scrambled_sobol_pair(point_, static_cast<std::uint32_t>(shuffle), seeds, shifts);
      bits = x;
      second_ = y;
    }
    ++dim_;
    return static_cast<double>((std::uint64_t(bits) << 21) | (next_u64() >> 43)) * 0x1.0p-53;
  }

  std::uint64_t s_[4];
  // The Sobol' point: its index, its scramble, and the next dimension to draw;
  // kPointDims + 1 for a stream without one.
  std::uint32_t point_ = 0;
  std::uint64_t scramble_ = 0;
  std::uint32_t second_ = 0;  // the pair's second coordinate, made with its first
  int dim_ = kPointDims + 1;
};

// Several uniform numbers for one call, drawn in a sequenced order: f(rng.uniform(),
// rng.uniform()) would leave the order to the compiler (g++ draws the last argument
// first, clang the first). These draw the last one first, as every g++ build of stokeslux
// has, so the streams and results stay what they were, whatever the compiler.
// With a Sobol' point (Rng::with_point) the two of draw2, and the last two of draw3 (every
// caller's pair: a direction or a point after a choice), are one pair of the point.
inline std::array<double, 2> draw2(Rng& rng) {
  if (rng.on_point()) {
    rng.align_to_pair();
    const double a = rng.uniform();
    const double b = rng.uniform();
    return {a, b};
  }
  const double b = rng.uniform();
  const double a = rng.uniform();
  return {a, b};
}
inline std::array<double, 3> draw3(Rng& rng) {
  if (rng.on_point()) {
    const double a = rng.uniform();
    const auto [b, c] = draw2(rng);
    return {a, b, c};
  }
  const double c = rng.uniform();
  const double b = rng.uniform();
  const double a = rng.uniform();
  return {a, b, c};
}

}  // namespace stokeslux
