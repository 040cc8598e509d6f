// Scrambled Sobol' points (core/sobol.h) and the streams that use them (core/rng.h).

#include "core/sobol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/history_streams.h"
#include "core/rng.h"

namespace stokeslux {
namespace {

TEST(Sobol, FirstPointsAreJoeAndKuos) {
  // The first ten points of the sequence (its first two dimensions), as Joe and Kuo's
  // generator prints them: in Gray-code order (point n is index n XOR n / 2 here, the same
  // points in every aligned block of a power of two).
  const double expected[10][2] = {{0, 0},           {0.5, 0.5},      {0.75, 0.25},   {0.25, 0.75},
                                  {0.375, 0.375},   {0.875, 0.875},  {0.625, 0.125}, {0.125, 0.625},
                                  {0.1875, 0.3125}, {0.6875, 0.8125}};
  for (std::uint32_t i = 0; i < 10; ++i)
    for (int d = 0; d < 2; ++d)
      EXPECT_EQ(sobol_bits(i ^ (i >> 1), d) * 0x1.0p-32, expected[i][d]) << i << " " << d;
}

// Whether points [first, first + 2^m) of a pair fill every elementary box of area 2^-m
// (2^k x 2^(m-k) cells, every k) exactly once: a (0, m, 2)-net.
bool is_net(std::uint32_t first, int m, std::uint32_t shuffle, std::uint64_t seeds,
            std::uint64_t shifts) {
  const std::uint32_t n = 1u << m;
  for (int k = 0; k <= m; ++k) {
    std::vector<int> seen(n, 0);
    for (std::uint32_t i = first; i < first + n; ++i) {
      const auto [x, y] = scrambled_sobol_pair(i, shuffle, seeds, shifts);
      const std::uint32_t cx = k == 0 ? 0 : x >> (32 - k);
      const std::uint32_t cy = m - k == 0 ? 0 : y >> (32 - (m - k));
      if (seen[(cx << (m - k)) | cy]++) return false;
    }
  }
  return true;
}

TEST(Sobol, ScrambledShuffledPairsStayNetsInEveryPowerOfTwoBlock) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng keys(seed, 99);
    const auto shuffle = static_cast<std::uint32_t>(keys.next_u64());
    const std::uint64_t seeds = keys.next_u64(), shifts = keys.next_u64();
    for (int m = 0; m <= 10; ++m) {
      EXPECT_TRUE(is_net(0, m, shuffle, seeds, shifts)) << "prefix of 2^" << m;
      EXPECT_TRUE(is_net(3u << m, m, shuffle, seeds, shifts)) << "block 3 of 2^" << m;
    }
  }
}

TEST(Sobol, ThePairIsTheComposedScrambles) {
  for (std::uint32_t i : {0u, 1u, 2u, 77u, 1000u, 123456789u}) {
    const std::uint32_t shuffle = 0x9e3779b9u * (i + 1);
    const std::uint64_t seeds = 0x0123456789abcdefULL * (i + 3), shifts = 0xfedcba98ULL * (i + 5);
    const auto [x, y] = scrambled_sobol_pair(i, shuffle, seeds, shifts);
    const std::uint32_t j = owen_scramble(i, shuffle);
    EXPECT_EQ(x, owen_scramble(sobol_bits(j, 0), static_cast<std::uint32_t>(seeds)) ^
                     static_cast<std::uint32_t>(shifts));
    EXPECT_EQ(y, owen_scramble(sobol_bits(j, 1), static_cast<std::uint32_t>(seeds >> 32)) ^
                     static_cast<std::uint32_t>(shifts >> 32));
  }
}

TEST(Sobol, ReversesBits) {
  for (std::uint32_t x : {0u, 1u, 0x80000000u, 0x12345678u, 0xdeadbeefu, 0xffffffffu}) {
    std::uint32_t slow = 0;
    for (int b = 0; b < 32; ++b)
      slow |= ((x >> b) & 1u) << (31 - b);
    EXPECT_EQ(sobol_detail::reverse_bits(x), slow) << x;
  }
  static_assert(sobol_detail::reverse_bits(1u) == 0x80000000u);
}

TEST(Sobol, OwenScrambleKeepsAlignedBlocksOfIndices) {
  // Indices 0 .. 2^k - 1 go to one aligned block of 2^k: a prefix of the shuffled points is
  // a block of the sequence's, a net.
  for (int k = 0; k <= 12; ++k) {
    const std::uint32_t n = 1u << k;
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < n; ++i)
      out.push_back(owen_scramble(i, 0xabcdef12u));
    std::sort(out.begin(), out.end());
    EXPECT_EQ(out.back() - out.front(), n - 1) << k;
    EXPECT_EQ(out.front() % n, 0u) << k;
    EXPECT_TRUE(std::adjacent_find(out.begin(), out.end()) == out.end()) << k;
  }
}

TEST(Rqmc, EveryDrawIsUniformOverRandomizationsAndPairsAreStratified) {
  // Over many randomizations, the first draws of point 5 have the uniform's moments (the
  // scrambles and shifts make each exactly uniform); within one randomization, the first
  // 256 points' first pair fills every cell of a 16 x 16 grid once.
  constexpr int kR = 20000;
  const HistoryStreams streams{3, kR};
  double sum[4] = {}, sum2[4] = {};
  for (int r = 0; r < kR; ++r) {
    Rng rng = streams(5ull * kR + r);
    for (int d = 0; d < 4; ++d) {
      const double u = rng.uniform();
      ASSERT_GE(u, 0);
      ASSERT_LT(u, 1);
      sum[d] += u;
      sum2[d] += u * u;
    }
  }
  for (int d = 0; d < 4; ++d) {
    EXPECT_NEAR(sum[d] / kR, 0.5, 4 * std::sqrt(1.0 / 12 / kR)) << d;
    EXPECT_NEAR(sum2[d] / kR, 1.0 / 3, 4 * std::sqrt(4.0 / 45 / kR)) << d;
  }
  const HistoryStreams few{3, 4};
  std::vector<int> cells(256, 0);
  for (std::uint64_t j = 0; j < 256; ++j) {
    Rng rng = few(j * 4 + 1);  // randomization 1's point j
    const auto [a, b] = draw2(rng);
    ++cells[static_cast<int>(a * 16) * 16 + static_cast<int>(b * 16)];
  }
  EXPECT_TRUE(std::all_of(cells.begin(), cells.end(), [](int c) { return c == 1; }));
}

TEST(Rqmc, StreamsDrawTheirPointFirstThenTheGenerator) {
  const HistoryStreams plain{7, 0}, rqmc{7, 32};
  Rng a = plain(100), b = Rng(7, 100);
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(a.uniform(), b.uniform());  // without RQMC: the streams of old
  Rng q = rqmc(100), q2 = rqmc(100);
  for (int i = 0; i < 40; ++i)
    EXPECT_EQ(q.uniform(), q2.uniform());  // a history's numbers are its own
  EXPECT_EQ(rqmc.randomization(100), 4);
  // A detector's derived stream starts the point afresh under another scramble.
  Rng h = rqmc(100);
  Rng d1 = h.derived(11), d2 = h.derived(12);
  EXPECT_TRUE(d1.on_point());
  EXPECT_NE(d1.uniform(), d2.uniform());
  // draw2 takes a whole pair: after one single draw, it begins at the next pair (the same
  // point's 32 bits; the low bits are the generator's).
  Rng s = rqmc(100);
  s.uniform();
  const auto [x, y] = draw2(s);
  Rng t = rqmc(100);
  t.uniform();
  t.uniform();
  const auto high = [](double v) { return std::floor(v * 0x1.0p32); };
  EXPECT_EQ(high(x), high(t.uniform()));
  EXPECT_EQ(high(y), high(t.uniform()));
  // Past kPointDims draws the stream is the generator's.
  Rng u = rqmc(100);
  for (int i = 0; i < kPointDims; ++i)
    u.uniform();
  EXPECT_FALSE(u.on_point());
}

}  // namespace
}  // namespace stokeslux
