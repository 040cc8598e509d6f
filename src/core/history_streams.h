#pragma once
// Where each history of a run draws its random numbers. Independent histories: history i
// draws from Rng(seed, i). Randomized quasi-Monte Carlo with R randomizations
// (simulation.sampler: rqmc): history i is point i / R of the Sobol' sequence under
// randomization i mod R's scramble, its first kPointDims numbers taken from that point
// (core/rng.h, core/sobol.h). Each randomization's histories are then a scrambled Sobol'
// sequence, independent of the others', and its mean an unbiased estimate: the run's
// standard error comes from the scatter of the R means (results/tally.h). Either way
// history i's numbers depend on (seed, i) alone, so results do not depend on threads or
// ranks.

#include <cstdint>

#include "core/rng.h"

namespace stokeslux {

struct HistoryStreams {
  std::uint64_t seed = 1;
  int randomizations = 0;  // 0: independent histories

  // The randomization history i belongs to (0 without RQMC).
  int randomization(std::uint64_t i) const {
    return randomizations > 0 ? static_cast<int>(i % static_cast<std::uint64_t>(randomizations))
                              : 0;
  }
  Rng operator()(std::uint64_t i) const {
    if (randomizations <= 0) return Rng(seed, i);
    const std::uint64_t point = i / static_cast<std::uint64_t>(randomizations);
    // Past 2^32 points a randomization's sequence would repeat: plain histories from there.
    if (point >> 32) return Rng(seed, i);
    const std::uint64_t r = i % static_cast<std::uint64_t>(randomizations);
    Rng key(seed ^ 0x5250514D43ULL, r);  // "RQMC": a scramble per (seed, randomization)
    return Rng::with_point(seed, i, static_cast<std::uint32_t>(point), key.next_u64());
  }
};

}  // namespace stokeslux
