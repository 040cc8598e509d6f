// The forward local estimate (docs/physics.md, the local estimate). A history starts on a light
// (uniform point, cosine-weighted direction, unpolarized weight Q_0 = total flux) and is a chain of
// collisions r_n with Stokes weights Q_n in flux units. The emission point and every
// collision score every detector with the kernel of eq. 20,
//   k(r_n, r) = [R rho(r_n; in -> towards r) R] cos(at r_n) cos(at r) / |r - r_n|^2 Theta,
// using only the non-delta part of the material (each non-delta lobe's Mueller BRDF, rotated
// by the interaction step), expected-value scored whatever
// lobe the history follows next (docs/physics.md, the local estimate, note 2). Delta lobes score
// nothing: light whose last reflection before the detector is specular is missed by this estimator.
// The scalar weight rides along the same path (polarization-blind transport), so E_pol and
// E_scalar come from the same histories and their difference has its own small error.

#include "transport/local_estimate.h"

#include <algorithm>
#include <cmath>

#include "core/fast_tls.h"
#include "core/rng.h"
#include "optics/interaction.h"
#include "transport/detector_scoring.h"
#include "transport/forward_walk.h"

namespace stokeslux {

LocalEstimator::LocalEstimator(const Scene& scene, const TransportOptions& options)
    : scene_(scene),
      options_(options),
      exact_(exact_direct_light(scene, options)),
      light_primitive_(light_primitives(scene)),
      always_visible_(detectors_always_visible(scene)),
      arrays_(scene, {}) {}

void LocalEstimator::leave_out_near_fields(const std::vector<double>& radius) {
  near2_.clear();
  if (std::any_of(radius.begin(), radius.end(), [](double r) { return r > 0; }))
    for (double r : radius)
      near2_.push_back(r > 0 ? r * r : 0.0);
  arrays_ = DetectorArrays(scene_, near2_);
}

void LocalEstimator::trace(Rng& rng, HistoryScores& scores, PathCounters& counters,
                           std::vector<LightVertex>* vertices) const {
  if (vertices) vertices->clear();
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  // A path from every light, each with its own flux (stratified: no light-selection noise).
  const bool one_light = scene_.lights.size() == 1;
  STOKESLUX_FAST_TLS thread_local std::vector<double> before;
  int path_light = -1;  // the light the current path started at
  forward_walk_every_light(
      scene_, options_, light_primitive_, rng, counters,
      // n = 0: the source's own emission distribution is the kernel (cos / pi per flux).
      // A point-like light's is computed exactly once (exact_part), not per history.
      [&](const Vec3& p0, int prim, const Light& light) {
        path_light = static_cast<int>(&light - scene_.lights.data());
        if (!scores.light_row_of.empty()) scores.current_light = path_light;
        if (!light.has_area()) return;
        const double flux = one_light ? scene_.total_flux() : light.flux;
        std::vector<double>& e = pol_on ? scores.pol : scores.scalar;
        before.assign(e.begin(), e.end());
        score_detectors(
            scene_, p0, prim,
            [&](const Vec3& w, double& pol, double& scalar) {
              const double e = flux * light.emission_kernel(w);
              pol = pol_on ? e : 0;
              scalar = scalar_on ? e : 0;
            },
            [&](const Vec3& w) { return light.emitted(w, flux * light.emission_kernel(w)); },
            pol_on, options_.reweighted ? 1.0 : 0.0, scores, counters);
        // What the emission point scored is direct light.
        for (std::size_t k = 0; k < e.size(); ++k)
          scores.direct[k] += e[k] - before[k];
      },
      [](const Ray&, double, const Stokes&, double, double, bool) {},
      [&](const Hit& hit, const Material& m, const Vec3& d_in, const Stokes& Q, double q,
          double qm) {
        if (!m.has_nondelta()) return;
        const SurfaceFrame sf = hit.surface();
        const double side = dot(d_in, sf.n);
        const double ratio = q > 0 ? qm / q : 0.0;
        if (vertices) {
          LightVertex& z = vertices->emplace_back();
          z.point = hit.point;
          z.sf = sf;
          z.primitive = hit.primitive;
          z.material = hit.material;
          z.light = path_light;
          z.d_in = d_in;
          z.Q = Q;
          z.q = q;
          z.ratio = ratio;
          z.lambertian = m.lambertian_only();
          z.pol_out = pol_on ? m.brdf_lambert() * Q.L[0] : 0;
          z.scalar_out = scalar_on ? m.brdf_lambert() * q : 0;
          z.side = side;
        }
        if (m.lambertian_only()) {
          // The Lambertian lobe is the same ideal depolarizer towards every direction on the
          // lit side, so what leaves towards any detector is computed once per collision.
          const double f = m.brdf_lambert();
          const double pol_out = pol_on ? f * Q.L[0] : 0;
          const double scalar_out = scalar_on ? f * q : 0;
          if (always_visible_) {
            score_detectors_lambertian(arrays_, hit.point, sf.n, side, pol_out, scalar_out, ratio,
                                       pol_on, scores, counters);
            return;
          }
          score_detectors(
              scene_, hit.point, hit.primitive,
              [&](const Vec3& w, double& pol, double& scalar) {
                const double cos_w = dot(w, sf.n);
                if (cos_w * side >= 0) return;  // behind the surface: no reflection there
                pol = pol_out * std::fabs(cos_w);
                scalar = scalar_out * std::fabs(cos_w);
              },
              [&](const Vec3& w) {
                return unpolarized(pol_out * std::fabs(dot(w, sf.n)), make_frame(w, sf.n));
              },
              pol_on, ratio, scores, counters, near2());
          return;
        }
        // Any other non-delta lobe (rough metal, paint): its Mueller BRDF towards each
        // detector, through the interaction step.
        Stokes out;
        score_detectors(
            scene_, hit.point, hit.primitive,
            [&](const Vec3& w, double& pol, double& scalar) {
              const double cos_w = std::fabs(dot(w, sf.n));
              const LobeValue f = m.eval(sf, d_in, w);
              if (pol_on) {
                out = interact(Q, sf, w, f.m);
                for (double& x : out.L)
                  x *= cos_w;
                pol = out.L[0];
              }
              scalar = scalar_on ? f.scalar * q * cos_w : 0;
            },
            [&](const Vec3&) { return out; }, pol_on, ratio, scores, counters, near2());
      });
  scores.current_light = -1;
  if (!scene_.infinite_lights.empty()) score_direct_from_infinity(rng, scores, counters);
}

void LocalEstimator::score_direct_from_infinity(Rng& rng, HistoryScores& scores,
                                                PathCounters& counters) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const double ratio = options_.reweighted ? 1.0 : 0.0;
  for (std::size_t k = 0; k < scene_.detectors.size(); ++k) {
    const PointDetector& det = scene_.detectors[k];
    if (det.luminance()) continue;  // a pinhole: found by backward walks only
    for (int j : scene_.infinite_lights) {
      const Light& light = scene_.lights[j];
      const auto [u1, u2] = draw2(rng);
      double pdf;
      Vec3 w = light.sample_incoming(u1, u2, pdf);
      if (scene_.portals.serve_from(light)) {  // a sky seen through windows
        const auto [u3, u4] = draw2(rng);
        w = scene_.portals.aim(light, det.position, w, u1, u2, u3, u4, pdf);
      }
      const double cos_det = dot(w, det.normal);
      if (!(cos_det > 0) || !(pdf > 0)) continue;
      const double radiance = light.radiance_from(w);
      if (!(radiance > 0)) continue;
      ++counters.shadow_rays;
      const SegmentTransmission t =
          scene_.transmission(det.position, scene_.far_point(det.position, w), -1, true);
      if (t.blocked) continue;
      ++counters.contributions;
      const double g = cos_det / pdf;
      const double pol = pol_on ? t.apply(light.emitted(-w, radiance)).L[0] * g : 0;
      const double scalar = scalar_on ? radiance * g * t.scalar : 0;
      scores.pol[k] += pol;
      scores.scalar[k] += scalar;
      scores.reweighted[k] += scalar * ratio;
      scores.direct[k] += pol_on ? pol : scalar;
      scores.add_by_light(k, j, pol_on ? pol : scalar);
    }
  }
}

}  // namespace stokeslux
