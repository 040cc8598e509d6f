#pragma once
// Per-detector tallies over histories: mean and standard error of E_pol, E_scalar, their
// paired difference dE (much smaller error than either, since both ride the same paths),
// the direct part, and the indirect (reflected) part of E_pol (of E_scalar when the run
// has no polarized transport).

#include <vector>

#include "core/stats.h"
#include "transport/history.h"

namespace stokeslux {

struct DetectorTally {
  SampleSum pol, scalar, diff, direct, indirect;

  void merge(const DetectorTally& o) {
    pol.merge(o.pol);
    scalar.merge(o.scalar);
    diff.merge(o.diff);
    direct.merge(o.direct);
    indirect.merge(o.indirect);
  }
};

inline void add_history(const HistoryScores& h, std::vector<DetectorTally>& tallies,
                        bool polarized) {
  const std::vector<double>& primary = polarized ? h.pol : h.scalar;
  for (std::size_t i = 0; i < tallies.size(); ++i) {
    DetectorTally& t = tallies[i];
    t.pol.add(h.pol[i]);
    t.scalar.add(h.scalar[i]);
    t.diff.add(h.pol[i] - h.scalar[i]);
    t.direct.add(h.direct[i]);
    t.indirect.add(primary[i] - h.direct[i]);
  }
}

}  // namespace stokeslux
