#pragma once
// What one history leaves behind: its score at every detector (the polarized and scalar
// illuminance on the same path, the direct part, the local-estimate share, and the
// reweighted scalar model's illuminance).

#include <algorithm>
#include <vector>

namespace stokeslux {

struct HistoryScores {
  std::vector<double> pol, scalar, direct;  // one entry per detector, lux
  std::vector<double> reweighted;           // the reweighted model (TransportOptions::reweighted)
  // The pure local estimate's share of pol and scalar, for estimators that contain it as a
  // part (complete); the local estimator itself leaves these alone.
  std::vector<double> local_pol, local_scalar;
  // complete: the share of its split specular passes (CompleteEstimator), for balancing.
  std::vector<double> split_pol, split_scalar;

  explicit HistoryScores(std::size_t detectors)
      : pol(detectors),
        scalar(detectors),
        direct(detectors),
        reweighted(detectors),
        local_pol(detectors),
        local_scalar(detectors),
        split_pol(detectors),
        split_scalar(detectors) {}
  // Estimators overwrite local_* and split_* whole when they use them, so only the sums are
  // cleared.
  void clear() {
    std::fill(pol.begin(), pol.end(), 0.0);
    std::fill(scalar.begin(), scalar.end(), 0.0);
    std::fill(direct.begin(), direct.end(), 0.0);
    std::fill(reweighted.begin(), reweighted.end(), 0.0);
  }
};

}  // namespace stokeslux
