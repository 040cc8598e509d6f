#pragma once
// The direct light of the point-like lights (point, luminaire) at every detector, computed
// exactly: one shadow ray per light and detector (through thin sheets), no noise. The
// estimators built on the local estimate and the backward walk leave these lights' direct
// light out of their histories and the run adds this part to every mean (Estimator::
// exact_part): the same expectation, without the variance of picking a light per history.
// Area lights' direct light stays in the histories (it is an integral over the light).

#include <vector>

#include "results/history.h"
#include "results/simulation.h"
#include "scene/scene.h"

namespace stokeslux {

struct ExactDirect {
  // Per detector, in the rows an estimator's history would hold them: pol, scalar,
  // reweighted (= scalar: no reflection), direct, and the local estimate's share (which
  // contains the direct light).
  HistoryScores scores{0};
  // per_light[j][k]: light j's direct E at detector k (E_pol, or E_scalar without
  // polarized transport); empty for area lights.
  std::vector<std::vector<double>> per_light;
  bool any = false;  // some point-like light
};

ExactDirect exact_direct_light(const Scene& scene, const TransportOptions& options);

}  // namespace stokeslux
