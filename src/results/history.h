#pragma once
// What one history leaves behind: its score at every detector (the polarized and scalar
// illuminance on the same path, the direct part, the local-estimate share, and the
// reweighted scalar model's illuminance).

#include <algorithm>
#include <vector>

#include "scene/scene.h"

namespace stokeslux {

struct HistoryScores {
  std::vector<double> pol, scalar, direct;  // one entry per detector, lux
  std::vector<double> reweighted;           // the reweighted model (TransportOptions::reweighted)
  // The pure local estimate's share of pol and scalar, for estimators that contain it as a
  // part (complete); the local estimator itself leaves these alone.
  std::vector<double> local_pol, local_scalar;
  // complete: the share of its split specular passes (CompleteEstimator), for balancing.
  std::vector<double> split_pol, split_scalar;
  // The breakdown by light (track_lights): E (pol, or scalar without polarized transport)
  // from each light, at the detectors that have a row, row-major [row * lights + light].
  // Every score an estimator adds to pol (scalar) it also adds to its light's entry, so a
  // detector's entries add up to its score.
  std::vector<double> by_light;
  std::vector<int> light_row_of;  // per detector: its row, -1 for none; empty: no breakdown
  int lights = 0;
  int current_light = -1;  // forward walks: the light the path left

  // Entry `light` of detector k's breakdown, or null where it has none.
  double* light_entry(std::size_t k, int light) {
    if (light_row_of.empty() || light_row_of[k] < 0) return nullptr;
    return &by_light[static_cast<std::size_t>(light_row_of[k]) * lights + light];
  }
  // The row of detector k, or null.
  double* light_row(std::size_t k) {
    if (light_row_of.empty() || light_row_of[k] < 0) return nullptr;
    return &by_light[static_cast<std::size_t>(light_row_of[k]) * lights];
  }
  void add_by_light(std::size_t k, int light, double e) {
    if (double* x = light_entry(k, light)) *x += e;
  }
  // rows: per detector its row or -1 (Scene's light_breakdown_rows); n_lights lights.
  void track_lights(const std::vector<int>& rows, int n_lights) {
    light_row_of = rows;
    lights = n_lights;
    const int n = rows.empty() ? 0 : *std::max_element(rows.begin(), rows.end()) + 1;
    by_light.assign(static_cast<std::size_t>(n) * n_lights, 0.0);
  }
  std::size_t light_rows() const { return lights > 0 ? by_light.size() / lights : 0; }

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
    std::fill(by_light.begin(), by_light.end(), 0.0);
  }
};

// A history's scores for the scene's detectors, with its breakdown by light.
inline HistoryScores history_scores_for(const Scene& scene) {
  HistoryScores h(scene.detectors.size());
  h.track_lights(light_breakdown_rows(scene), static_cast<int>(scene.lights.size()));
  return h;
}

}  // namespace stokeslux
