#pragma once
// Per-detector tallies over histories: mean and standard error of E_pol, E_scalar, their
// paired difference dE (much smaller error than either, since both ride the same paths),
// the direct part, and the indirect (reflected) part of E_pol (of E_scalar when the run
// has no polarized transport).

#include <vector>

#include "core/stats.h"
#include "scene/detectors.h"
#include "transport/history.h"

namespace stokeslux {

// Where the pure local estimate's share of a history's score is.
enum class LocalPart {
  none,      // not an estimator built on the local estimate (backward)
  whole,     // the score is the local estimate (local)
  separate,  // in HistoryScores::local_* (complete)
};

struct DetectorTally {
  SampleSum pol, scalar, diff, direct, indirect;
  SampleSum local_pol, local_scalar, missed;  // missed: what the local estimate misses
  // complete's split specular passes (`split`) and the rest of the score, of the primary
  // quantity and of dE, for balancing the two (CompleteEstimator::balance).
  SampleSum split, rest, split_diff, rest_diff;
  SampleSum mirror, angular;  // the mirror model, and E_scalar - E_mirror

  void merge(const DetectorTally& o) {
    pol.merge(o.pol);
    scalar.merge(o.scalar);
    diff.merge(o.diff);
    direct.merge(o.direct);
    indirect.merge(o.indirect);
    local_pol.merge(o.local_pol);
    local_scalar.merge(o.local_scalar);
    missed.merge(o.missed);
    split.merge(o.split);
    rest.merge(o.rest);
    split_diff.merge(o.split_diff);
    rest_diff.merge(o.rest_diff);
    mirror.merge(o.mirror);
    angular.merge(o.angular);
  }
};

// tallies holds one entry per detector and then one per grid, whose pol and scalar sums
// take the history's average over the grid's points.
inline void add_history(const HistoryScores& h, std::vector<DetectorTally>& tallies, bool polarized,
                        LocalPart local, const std::vector<DetectorGrid>& grids) {
  const std::vector<double>& primary = polarized ? h.pol : h.scalar;
  const std::vector<double>& lp = local == LocalPart::separate ? h.local_pol : h.pol;
  const std::vector<double>& ls = local == LocalPart::separate ? h.local_scalar : h.scalar;
  const std::size_t n_det = h.pol.size();
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const std::size_t n = static_cast<std::size_t>(grids[g].nx) * grids[g].ny;
    double pol = 0, scalar = 0;
    for (std::size_t k = grids[g].first; k < grids[g].first + n; ++k) {
      pol += h.pol[k];
      scalar += h.scalar[k];
    }
    tallies[n_det + g].pol.add(pol / n);
    tallies[n_det + g].scalar.add(scalar / n);
  }
  for (std::size_t i = 0; i < n_det; ++i) {
    DetectorTally& t = tallies[i];
    t.pol.add(h.pol[i]);
    t.scalar.add(h.scalar[i]);
    t.diff.add(h.pol[i] - h.scalar[i]);
    t.direct.add(h.direct[i]);
    t.indirect.add(primary[i] - h.direct[i]);
    t.mirror.add(h.mirror[i]);
    t.angular.add(h.scalar[i] - h.mirror[i]);
    if (local != LocalPart::none) {
      t.local_pol.add(lp[i]);
      t.local_scalar.add(ls[i]);
      t.missed.add(primary[i] - (polarized ? lp[i] : ls[i]));
    }
    if (local == LocalPart::separate) {
      const double sp = polarized ? h.split_pol[i] : h.split_scalar[i];
      const double sd = h.split_pol[i] - h.split_scalar[i];
      t.split.add(sp);
      t.rest.add(primary[i] - sp);
      t.split_diff.add(sd);
      t.rest_diff.add(h.pol[i] - h.scalar[i] - sd);
    }
  }
}

}  // namespace stokeslux
