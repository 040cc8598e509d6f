#pragma once
// Owen-scrambled, shuffled two-dimensional Sobol' points: the low-discrepancy part of
// randomized quasi-Monte Carlo (RQMC: core/rng.h's Rng::with_point, docs/precision.md
// "Randomized quasi-Monte Carlo").
//
// A walk's draws are taken in pairs (a direction, a point on a light), each pair from the
// first two dimensions of the Sobol' sequence (van der Corput's and its partner, a
// (0, 2)-sequence: every power-of-two prefix is stratified in every elementary box), as
// in pbrt-v4's padded Sobol' sampler and B. Burley, "Practical hash-based Owen
// scrambling", JCGT 9(4), 2020. Each pair has its own random shuffle of the points (a
// nested uniform scramble of the index, which keeps every aligned power-of-two block of
// indices a block) and its own scramble of the coordinates (a nested uniform scramble by
// hashing, with N. Vegdahl's hash from "Building a better LK hash", 2021, then a random
// digital shift, so that every coordinate is exactly uniform whatever the hash's
// quality). Pairs of different dimensions of one Sobol' sequence would be better still
// for smooth integrands, but Sobol's higher dimensions have badly distributed
// two-dimensional projections at a few hundred points, and a walk that must hit a small,
// bright target (the sun through a window after a specular bounce) then scores in many
// points of a randomization at once or in none: measured, a daylight room's errors grew
// tenfold. Shuffled pairs never do worse than independent points by more than a little.

#include <array>
#include <cstdint>

namespace stokeslux {

namespace sobol_detail {

constexpr std::uint32_t reverse_bits(std::uint32_t x) {
#if defined(__clang__)
  if (!__builtin_is_constant_evaluated()) return __builtin_bitreverse32(x);
#endif
  // The bytes in one instruction, then the bits within each byte.
  x = __builtin_bswap32(x);
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
}

// The hash of a nested uniform scramble, on a bit-reversed value: multiplying and adding
// carry only towards the more significant bits, so each bit of the result depends only on
// the seed and the bits below it, which are the more significant bits of the value.
constexpr std::uint32_t lk_hash(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

}  // namespace sobol_detail

// Point `index` of the unscrambled two-dimensional Sobol' sequence, coordinate `dim` (0 or
// 1), as 32 bits of a binary fraction. Dimension 0 is van der Corput's radical inverse;
// dimension 1's generator matrix is Pascal's triangle mod 2 (direction numbers
// v_k = v_{k-1} XOR v_{k-1} / 2, from v_0 = 1/2).
constexpr std::uint32_t sobol_bits(std::uint32_t index, int dim) {
  if (dim == 0) return sobol_detail::reverse_bits(index);
  std::uint32_t x = 0, v = 0x80000000u;
  for (; index != 0; index >>= 1, v ^= v >> 1)
    x ^= v & (0u - (index & 1u));  // without branches: the index's bits are random
  return x;
}

// A nested uniform (Owen) scramble of 32 bits: each bit flipped or not by a hash of the
// seed and the bits more significant than it. As a map of indices, it takes every
// aligned block of 2^k indices onto an aligned block.
constexpr std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
  using namespace sobol_detail;
  return reverse_bits(lk_hash(reverse_bits(x), seed));
}

// Both coordinates of point `index` of a pair, its points shuffled with `shuffle` and its
// coordinates scrambled with the halves of `seeds` and shifted digitally by the halves of
// `shifts`, as 32 bits each: the same as owen_scramble(sobol_bits(owen_scramble(index,
// shuffle), d), seed_d) ^ shift_d, with fewer bit reversals (the scramble's hash works on
// reversed values: van der Corput's reversed is the index itself, and dimension 1's is made
// from reversed direction numbers, r_k = r_{k-1} XOR 2 r_{k-1}).
constexpr std::array<std::uint32_t, 2> scrambled_sobol_pair(std::uint32_t index,
                                                            std::uint32_t shuffle,
                                                            std::uint64_t seeds,
                                                            std::uint64_t shifts) {
  using namespace sobol_detail;
  const std::uint32_t i = owen_scramble(index, shuffle);
  std::uint32_t y = 0, r = 1;
  for (std::uint32_t j = i; j != 0; j >>= 1, r ^= r << 1)
    y ^= r & (0u - (j & 1u));
  return {reverse_bits(lk_hash(i, static_cast<std::uint32_t>(seeds))) ^
              static_cast<std::uint32_t>(shifts),
          reverse_bits(lk_hash(y, static_cast<std::uint32_t>(seeds >> 32))) ^
              static_cast<std::uint32_t>(shifts >> 32)};
}

}  // namespace stokeslux
