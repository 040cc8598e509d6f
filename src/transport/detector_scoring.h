#pragma once
// Scoring every detector from a point whose outgoing intensity is known (eq. 20's kernel
// times the detector's cosine over the squared distance, through thin sheets): the local
// estimate's emission and collision scores, and the exact direct light of point-like
// lights (transport/exact_direct.h).

#include <cmath>
#include <cstdint>
#include <vector>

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

// The detectors' positions, normals and radii side by side (a collision's scores read them
// in one sweep), for the scoring of a Lambertian collision below. Luminance detectors get
// an infinite near field: nothing scores them.
struct DetectorArrays {
  std::vector<double> x, y, z, nx, ny, nz, near2, exclusion2;
  DetectorArrays(const Scene& scene, const std::vector<double>& near2_in) {
    for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
      const PointDetector& d = scene.detectors[k];
      x.push_back(d.position.x);
      y.push_back(d.position.y);
      z.push_back(d.position.z);
      nx.push_back(d.normal.x);
      ny.push_back(d.normal.y);
      nz.push_back(d.normal.z);
      near2.push_back(d.luminance() ? kInfinity : (near2_in.empty() ? 0.0 : near2_in[k]));
      exclusion2.push_back(d.exclusion_radius * d.exclusion_radius);
    }
  }
};

// Whether no segment between a surface point and a detector can be blocked or pass a sheet:
// an empty convex room (Scene::occluded) without thin sheets.
inline bool detectors_always_visible(const Scene& scene) {
  if (!scene.empty_convex_room() || scene.has_sheets) return false;
  for (const PointDetector& d : scene.detectors)
    if (!scene.in_scene_box(d.position)) return false;
  return true;
}

// score_detectors() for a Lambertian-only collision at p (normal n, arriving side `side` =
// dot(d_in, n)) sending pol_out and scalar_out per unit cosine, where every detector is
// visible (detectors_always_visible): the same arithmetic, so the same scores to the bit.
inline void score_detectors_lambertian(const DetectorArrays& d, const Vec3& p, const Vec3& n,
                                       double side, double pol_out, double scalar_out,
                                       double reweight, bool pol_on, HistoryScores& scores,
                                       PathCounters& counters) {
  double* pol_k = scores.pol.data();
  double* scalar_k = scores.scalar.data();
  double* reweighted_k = scores.reweighted.data();
  std::uint64_t scored = 0;
  const std::size_t count = d.x.size();
  for (std::size_t k = 0; k < count; ++k) {
    const double wx0 = d.x[k] - p.x, wy0 = d.y[k] - p.y, wz0 = d.z[k] - p.z;
    const double d2 = wx0 * wx0 + wy0 * wy0 + wz0 * wz0;
    if (d2 == 0 || d2 < d.near2[k]) continue;
    const double inv = 1.0 / std::sqrt(d2);
    const double wx = wx0 * inv, wy = wy0 * inv, wz = wz0 * inv;
    const double cos_det = -(wx * d.nx[k] + wy * d.ny[k] + wz * d.nz[k]);
    if (cos_det <= 0) continue;
    const double cos_w = wx * n.x + wy * n.y + wz * n.z;
    if (cos_w * side >= 0) continue;  // behind the surface: no reflection there
    const double pol = pol_out * std::fabs(cos_w), scalar = scalar_out * std::fabs(cos_w);
    if (pol == 0 && scalar == 0) continue;
    ++scored;
    const double r2 = d.exclusion2[k];
    const double g = d2 < r2 ? cos_det * 3 / r2 : cos_det / d2;
    pol_k[k] += pol * g;
    scalar_k[k] += scalar * g;
    reweighted_k[k] += scalar * g * reweight;
    if (scores.current_light >= 0)
      scores.add_by_light(k, scores.current_light, (pol_on ? pol : scalar) * g);
  }
  counters.shadow_rays += scored;
  counters.contributions += scored;
}

}  // namespace stokeslux
