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
#include "transport/forward_walk.h"

namespace stokeslux {

namespace {

// Scores every detector from point p (on primitive `prim`) given, per unit direction w
// towards the detector, the polarized and scalar intensities leaving p along w.
template <class Kernel>
void score_detectors(const Scene& scene, const Vec3& p, int prim, Kernel&& kernel,
                     double mirror_ratio, HistoryScores& scores, PathCounters& counters) {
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
    ++counters.contributions;
    const double g = cos_det / d2;
    scores.pol[k] += pol * g;
    scores.scalar[k] += scalar * g;
    scores.mirror[k] += scalar * g * mirror_ratio;
  }
}

}  // namespace

LocalEstimator::LocalEstimator(const Scene& scene, const TransportOptions& options)
    : scene_(scene), options_(options), light_primitive_(light_primitives(scene)) {}

void LocalEstimator::trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const double flux = scene_.total_flux();
  forward_walk(
      scene_, options_, light_primitive_, rng, counters,
      // n = 0: the source's own emission distribution is the kernel (cos / pi per flux).
      [&](const Vec3& p0, int prim, const Light& light) {
        score_detectors(
            scene_, p0, prim,
            [&](const Vec3& w, double& pol, double& scalar) {
              const double e = flux * light.emission_kernel(w);
              pol = pol_on ? e : 0;
              scalar = scalar_on ? e : 0;
            },
            options_.mirror_model ? 1.0 : 0.0, scores, counters);
        // Everything scored so far is direct light (the scores arrive cleared).
        scores.direct = pol_on ? scores.pol : scores.scalar;
      },
      [](const Ray&, double, const Stokes&, double, double, bool) {},
      [&](const Hit& hit, const Material& m, const Vec3& d_in, const Stokes& Q, double q,
          double qm) {
        if (!m.has_diffuse()) return;
        const Vec3& n = hit.normal;
        // The Lambertian lobe is the same ideal depolarizer towards every direction on the lit
        // side, so what leaves towards any detector is computed once per collision.
        const Mueller brdf = m.diffuse_brdf(d_in, -d_in, n);
        const double pol_out = pol_on ? interact_intensity(Q, n, brdf) : 0;
        const double scalar_out = scalar_on ? interact_scalar(q, brdf) : 0;
        const double side = dot(d_in, n);
        score_detectors(
            scene_, hit.point, hit.primitive,
            [&](const Vec3& w, double& pol, double& scalar) {
              const double cos_w = dot(w, n);
              if (cos_w * side >= 0) return;  // behind the surface: no reflection there
              pol = pol_out * std::fabs(cos_w);
              scalar = scalar_out * std::fabs(cos_w);
            },
            q > 0 ? qm / q : 0.0, scores, counters);
      });
}

}  // namespace stokeslux
