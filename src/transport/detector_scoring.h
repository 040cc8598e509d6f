#pragma once
// Scoring every detector from a point whose outgoing intensity is known (eq. 20's kernel
// times the detector's cosine over the squared distance, through thin sheets): the local
// estimate's emission and collision scores, and the exact direct light of point-like
// lights (transport/exact_direct.h).

#include <cmath>

#include "results/history.h"
#include "results/results.h"
#include "scene/scene.h"

namespace stokeslux {

// Scores every detector from point p (on primitive `prim`). `kernel(w, pol, scalar)` gives
// the polarized and scalar intensities leaving p towards unit direction w; when the shadow
// ray crosses thin sheets (Scene::transmission), `stokes(w)` gives the polarized light
// leaving along w as a Stokes vector, which the sheets' matrix then acts on. The light the
// score comes from is scores.current_light (-1: no breakdown by light). near2: per
// detector, the squared radius of its near field, which this point leaves to another
// estimate when it lies inside (complete's near passes; null: none).
template <class Kernel, class StokesTowards>
inline void score_detectors(const Scene& scene, const Vec3& p, int prim, Kernel&& kernel,
                            StokesTowards&& stokes, bool pol_on, double reweight,
                            HistoryScores& scores, PathCounters& counters,
                            const double* near2 = nullptr) {
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    const PointDetector& det = scene.detectors[k];
    if (det.luminance()) continue;  // a pinhole: found by backward walks only
    Vec3 w = det.position - p;
    const double d2 = length_squared(w);
    if (d2 == 0 || (near2 && d2 < near2[k])) continue;
    w = w / std::sqrt(d2);
    const double cos_det = -dot(w, det.normal);
    if (cos_det <= 0) continue;
    double pol = 0, scalar = 0;
    kernel(w, pol, scalar);
    if (pol == 0 && scalar == 0) continue;
    ++counters.shadow_rays;
    const SegmentTransmission t = scene.transmission(p, det.position, prim, false);
    if (t.blocked) continue;
    if (!t.identity) {
      if (pol_on) pol = t.apply(stokes(w)).L[0];
      scalar *= t.scalar;
    }
    ++counters.contributions;
    // Inside the exclusion ball 1 / r^2 becomes its average over the ball, 3 / R^2: over
    // a uniform density of points in the ball the integral is the same (4 pi R), but the
    // score stays bounded. Points on a surface near the detector are not uniform in the
    // ball, and there the average is biased (README: exclusion radius).
    const double R = det.exclusion_radius;
    const double g = d2 < R * R ? cos_det * 3 / (R * R) : cos_det / d2;
    scores.pol[k] += pol * g;
    scores.scalar[k] += scalar * g;
    scores.reweighted[k] += scalar * g * reweight;
    if (scores.current_light >= 0)
      scores.add_by_light(k, scores.current_light, (pol_on ? pol : scalar) * g);
  }
}

}  // namespace stokeslux
