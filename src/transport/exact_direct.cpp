#include "transport/exact_direct.h"

#include "transport/detector_scoring.h"
#include "transport/forward_walk.h"

namespace stokeslux {

ExactDirect exact_direct_light(const Scene& scene, const TransportOptions& options) {
  const std::size_t n = scene.detectors.size();
  const bool pol_on = options.polarized, scalar_on = options.scalar;
  ExactDirect e;
  e.scores = history_scores_for(scene);
  e.per_light.resize(scene.lights.size());
  const std::vector<int> body = light_primitives(scene);
  PathCounters unused;
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    const Light& light = scene.lights[j];
    if (!light.point_like()) continue;
    e.any = true;
    // The same scores as the local estimate's emission from this light with the whole
    // flux, each light on its own.
    HistoryScores one(n);
    score_detectors(
        scene, light.center, body[j],
        [&](const Vec3& w, double& pol, double& scalar) {
          const double I = light.flux * light.emission_kernel(w);
          pol = pol_on ? I : 0;
          scalar = scalar_on ? I : 0;
        },
        [&](const Vec3& w) { return light.emitted(w, light.flux * light.emission_kernel(w)); },
        pol_on, options.reweighted ? 1.0 : 0.0, one, unused);
    e.per_light[j] = pol_on ? one.pol : one.scalar;
    for (std::size_t k = 0; k < n; ++k) {
      e.scores.add_by_light(k, static_cast<int>(j), e.per_light[j][k]);
      e.scores.pol[k] += one.pol[k];
      e.scores.scalar[k] += one.scalar[k];
      e.scores.reweighted[k] += one.reweighted[k];
    }
  }
  e.scores.direct = pol_on ? e.scores.pol : e.scores.scalar;
  e.scores.local_pol = e.scores.pol;
  e.scores.local_scalar = e.scores.scalar;
  return e;
}

}  // namespace stokeslux
