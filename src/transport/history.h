#pragma once
// What one history leaves behind: its score at every detector (the polarized and scalar
// illuminance on the same path, and the direct part).

#include <algorithm>
#include <vector>

namespace stokeslux {

struct HistoryScores {
  std::vector<double> pol, scalar, direct;  // one entry per detector, lux

  explicit HistoryScores(std::size_t detectors)
      : pol(detectors), scalar(detectors), direct(detectors) {}
  void clear() {
    std::fill(pol.begin(), pol.end(), 0.0);
    std::fill(scalar.begin(), scalar.end(), 0.0);
    std::fill(direct.begin(), direct.end(), 0.0);
  }
};

}  // namespace stokeslux
