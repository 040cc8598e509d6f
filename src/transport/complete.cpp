#include "transport/complete.h"

#include <numbers>

#include "core/sampling.h"

namespace stokeslux {

void CompleteEstimator::trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const {
  constexpr double kPi = std::numbers::pi;
  local_.trace(rng, scores, counters);
  scores.local_pol = scores.pol;
  scores.local_scalar = scores.scalar;
  for (std::size_t k = 0; k < scene_.detectors.size(); ++k) {
    const PointDetector& det = scene_.detectors[k];
    if (!scene_.mirrors.empty()) {
      // Point-like lights seen in a planar specular facet: no walk can hit them.
      WalkScore image;
      walker_.connect_via_mirrors(det.position, -1, det.normal, detector_response(det.normal),
                                  image, options_.mirror_model ? 1.0 : 0.0, counters);
      scores.pol[k] += image.pol;
      scores.scalar[k] += image.scalar;
      scores.mirror[k] += image.mirror;
    }
    const Vec3 dir = sample_cosine_hemisphere(det.normal, rng.uniform(), rng.uniform());
    const Hit hit = scene_.intersect({det.position, dir}, -1);
    if (!hit.found()) continue;
    if ((!hit.front && !hit.two_sided) || hit.material < 0) continue;
    const Material& m = scene_.materials[hit.material];
    if (!m.has_delta()) continue;
    ++counters.collisions;
    // Forced delta lobe: its share a of eq. 21 times its own matrix; cos / pdf = pi.
    const Vec3 mirror = reflect(dir, hit.normal);
    const Mueller lobe = m.specular_fraction * m.specular_mueller(dot(dir, hit.normal));
    const Importance at_detector{{kPi, 0, 0, 0}, make_frame(-dir, det.normal)};
    WalkState s;
    s.origin = hit.point;
    s.primitive = hit.primitive;
    s.dir = mirror;
    if (options_.polarized) s.pol = interact_adjoint(at_detector, hit.normal, -mirror, lobe);
    s.scalar = interact_scalar(kPi, lobe);
    s.delta = true;
    if (options_.mirror_model)
      s.mirror_ratio = scene_.mirror_factor(hit.material, dot(dir, hit.normal));
    WalkScore score;
    walker_.walk(s, rng, score, counters);
    scores.pol[k] += score.pol;
    scores.scalar[k] += score.scalar;
    scores.mirror[k] += score.mirror;
  }
}

}  // namespace stokeslux
