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
    if (walker_.uses_images()) {
      // Mirror images: lights seen through chains of planar specular facets.
      WalkScore image;
      walker_.connect_via_mirrors(det.position, -1, det.normal, detector_response(det.normal), rng,
                                  image, options_.mirror_model ? 1.0 : 0.0, counters);
      scores.pol[k] += image.pol;
      scores.scalar[k] += image.scalar;
      scores.mirror[k] += image.mirror;
    }
    const Vec3 dir = sample_cosine_hemisphere(det.normal, rng.uniform(), rng.uniform());
    // The detector's importance for light arriving along -dir; cos / pdf = pi.
    Importance imp{{kPi, 0, 0, 0}, make_frame(-dir, det.normal)};
    double imp_scalar = kPi;
    Vec3 origin = det.position;
    int prim = -1;
    // Thin sheets in front of the detector are passed with their matrices (the local
    // estimate's shadow rays pass them too); the first other surface ends the search.
    for (int crossing = 0; crossing < 64; ++crossing) {
      const Hit hit = scene_.intersect({origin, dir}, prim);
      if (!hit.found() || scene_.absorbs(hit)) break;
      const Material& m = scene_.materials[hit.material];
      if (!m.has_delta() && !m.has_null()) break;
      ++counters.collisions;
      const SurfaceFrame sf = hit.surface();
      for (int j = 0; j < m.count; ++j) {
        const unsigned flags = m.lobe_flags(j);
        if (m.share[j] <= 0 || !(flags & kDelta) || (flags & kNull)) continue;
        // Forced delta lobe (reflection or refraction): its share times its own matrix.
        const BxdfSample smp = m.sample_lobe(j, sf, dir, 0, 0, TransportMode::radiance);
        if (smp.scalar_weight <= 0 && smp.weight(0, 0) <= 0) continue;
        WalkState s;
        s.origin = hit.point;
        s.primitive = hit.primitive;
        s.dir = smp.direction;
        if (options_.polarized)
          s.pol = interact_adjoint(imp, sf, -smp.direction, m.share[j] * smp.weight);
        s.scalar = imp_scalar * (m.share[j] * smp.scalar_weight);
        s.delta = true;
        // The detector connected by images: a planar reflection is the chain's first link.
        s.chain = flags & kReflection && scene_.planar(hit.primitive) ? 1 : -1;
        if (options_.mirror_model)
          s.mirror_ratio = scene_.mirror_factor(hit.material, j, dot(dir, sf.n));
        WalkScore score;
        walker_.walk(s, rng, score, counters);
        scores.pol[k] += score.pol;
        scores.scalar[k] += score.scalar;
        scores.mirror[k] += score.mirror;
      }
      if (!m.has_null()) break;
      const LobeValue through = m.null_transmission(sf, -dir);
      if (options_.polarized) imp = interact_adjoint(imp, sf, -dir, through.m);
      imp_scalar *= through.scalar;
      origin = hit.point;
      prim = hit.primitive;
    }
  }
}

}  // namespace stokeslux
