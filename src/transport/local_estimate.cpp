// The forward local estimate (MODEL.md section 5). A history starts on a light (uniform
// point, cosine-weighted direction, unpolarized weight Q_0 = total flux) and is a chain of
// collisions r_n with Stokes weights Q_n in flux units. The emission point and every
// collision score every detector with the kernel of eq. 20,
//   k(r_n, r) = [R rho(r_n; in -> towards r) R] cos(at r_n) cos(at r) / |r - r_n|^2 Theta,
// using only the non-delta (diffuse) part of the material, expected-value scored whatever
// lobe the history follows next (MODEL.md section 5 note 2). Delta lobes score nothing:
// light whose last reflection before the detector is specular is missed by this estimator.
// The scalar weight rides along the same path (polarization-blind transport), so E_pol and
// E_scalar come from the same histories and their difference has its own small error.

#include "transport/local_estimate.h"

#include <algorithm>
#include <cmath>

#include "optics/interaction.h"

namespace stokeslux {

namespace {

// Scores every detector from point p (on primitive `prim`) given, per unit direction w
// towards the detector, the polarized and scalar intensities leaving p along w.
template <class Kernel>
void score_detectors(const Scene& scene, const Vec3& p, int prim, Kernel&& kernel,
                     HistoryScores& scores, PathCounters& counters) {
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    const PointDetector& det = scene.detectors[k];
    Vec3 w = det.position - p;
    const double d2 = length_squared(w);
    if (d2 == 0) continue;
    w = w / std::sqrt(d2);
    const double cos_det = -dot(w, det.normal);
    if (cos_det <= 0) continue;
    double pol = 0, scalar = 0;
    kernel(w, pol, scalar);
    if (pol == 0 && scalar == 0) continue;
    ++counters.shadow_rays;
    if (scene.occluded(p, det.position, prim)) continue;
    const double g = cos_det / d2;
    scores.pol[k] += pol * g;
    scores.scalar[k] += scalar * g;
  }
}

}  // namespace

LocalEstimator::LocalEstimator(const Scene& scene, const TransportOptions& options)
    : scene_(scene), options_(options), light_primitive_(scene.lights.size(), -1) {
  for (std::size_t i = 0; i < scene.primitives.size(); ++i)
    if (scene.primitives[i].light >= 0)
      light_primitive_[scene.primitives[i].light] = static_cast<int>(i);
}

void LocalEstimator::trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const {
  const double flux = scene_.total_flux();
  const int light_index = scene_.pick_light(scene_.lights.size() > 1 ? rng.uniform() : 0.0);
  const DiscLight& light = scene_.lights[light_index];
  const Vec3 p0 = light.sample_point(rng.uniform(), rng.uniform());
  const Vec3 d0 = light.sample_direction(rng.uniform(), rng.uniform());
  int prim = light_primitive_[light_index];

  // n = 0: the source's own emission distribution is the kernel (cos / pi per flux).
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  score_detectors(
      scene_, p0, prim,
      [&](const Vec3& w, double& pol, double& scalar) {
        const double e = flux * light.emission_kernel(w);
        pol = pol_on ? e : 0;
        scalar = scalar_on ? e : 0;
      },
      scores, counters);
  // Everything scored so far is direct light (the scores arrive cleared).
  scores.direct = pol_on ? scores.pol : scores.scalar;

  Stokes Q = unpolarized(flux, make_frame(d0, light.u_axis));
  double q = flux;
  Ray ray{p0, d0};
  for (int bounce = 0; bounce < options_.max_bounces; ++bounce) {
    const Hit hit = scene_.intersect(ray, prim);
    if (!hit.found()) {
      ++counters.leaked;
      return;
    }
    const Primitive& surface = scene_.primitives[hit.primitive];
    // The back of a closed shape and material-less bodies (lights) absorb.
    if ((!hit.front && !surface.two_sided) || surface.material < 0) return;
    ++counters.collisions;
    const Material& m = scene_.materials[surface.material];
    const Vec3& n = hit.normal;
    if (m.has_diffuse()) {
      score_detectors(
          scene_, hit.point, hit.primitive,
          [&](const Vec3& w, double& pol, double& scalar) {
            const Mueller brdf = m.diffuse_brdf(ray.dir, w, n);
            const double cos_out = std::fabs(dot(w, n));
            pol = pol_on ? interact_intensity(Q, n, brdf) * cos_out : 0;
            scalar = scalar_on ? interact_scalar(q, brdf) * cos_out : 0;
          },
          scores, counters);
    }
    const MaterialSample s = m.sample(ray.dir, n, rng.uniform(), rng.uniform(), rng.uniform());
    if (!s.valid) return;
    if (pol_on) Q = interact(Q, n, s.direction, s.weight);
    q = interact_scalar(q, s.weight);

    const double throughput = std::max(pol_on ? Q.L[0] : 0.0, scalar_on ? q : 0.0) / flux;
    if (throughput <= 0) return;
    if (bounce + 1 >= options_.roulette_depth && throughput < options_.roulette_threshold) {
      const double survive = throughput / options_.roulette_threshold;
      if (rng.uniform() >= survive) return;
      for (double& x : Q.L)
        x /= survive;
      q /= survive;
    }
    ray = {hit.point, s.direction};
    prim = hit.primitive;
  }
  ++counters.truncated;
}

}  // namespace stokeslux
