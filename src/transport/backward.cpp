#include "transport/backward.h"

#include <cmath>
#include <numbers>

#include "core/sampling.h"

namespace stokeslux {

void BackwardEstimator::trace(Rng& history_rng, HistoryScores& scores,
                              PathCounters& counters) const {
  constexpr double kPi = std::numbers::pi;
  for (std::size_t k = 0; k < scene_.detectors.size(); ++k) {
    const PointDetector& det = scene_.detectors[k];
    Rng rng = history_rng.derived(stream_keys_[k]);
    WalkScore score;
    score.by_light = scores.light_row(k);
    if (det.luminance()) {
      walker_.look(det, rng, score, counters);
      add_walk_score(score, k, scores);
      continue;
    }
    const double ratio = options_.reweighted ? 1.0 : 0.0;
    // E = integral of L cos over the hemisphere. Next-event estimation: a point on a light;
    // a point-like light's direct light is the exact part (exact_part), not scored here.
    walker_.connect_to_sampled_light(
        det.position, -1, det.normal, detector_response(det.normal),
        [&](const Vec3& d_in) { return std::fabs(dot(d_in, det.normal)) / kPi; }, rng, score, ratio,
        counters, /*area_only=*/true);
    score.direct = options_.polarized ? score.pol : score.scalar;
    // Point-like lights seen in specular facets (not direct light).
    if (walker_.uses_images())
      walker_.connect_via_mirrors(det.position, -1, det.normal, detector_response(det.normal), rng,
                                  score, ratio, counters);
    // The walk: a cosine-weighted direction, weight cos / pdf = pi.
    WalkState s;
    s.origin = det.position;
    s.normal = det.normal;
    const auto [u1, u2] = draw2(rng);
    s.dir = sample_cosine_hemisphere(det.normal, u1, u2);
    s.pol = {{kPi, 0, 0, 0}, make_frame(-s.dir, det.normal)};
    s.scalar = kPi;
    s.pdf = dot(s.dir, det.normal) / kPi;
    s.from_detector = true;
    s.chain = 0;  // the detector connected by images
    s.reweight = ratio;
    walker_.walk(s, rng, score, counters);
    add_walk_score(score, k, scores);
  }
}

}  // namespace stokeslux
