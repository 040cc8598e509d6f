#include "transport/direct.h"

#include <numbers>

#include "transport/forward_walk.h"

namespace stokeslux {

DirectEstimator::DirectEstimator(const Scene& scene, const TransportOptions& options)
    : scene_(scene), options_(options), light_primitive_(light_primitives(scene)) {}

void DirectEstimator::trace(Rng& rng, HistoryScores& scores, PathCounters& counters) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  forward_walk(
      scene_, options_, light_primitive_, rng, counters,
      [&](const Vec3&, int, const Light& light) {
        scores.current_light = static_cast<int>(&light - scene_.lights.data());
      },
      [&](const Ray& ray, double t_end, const Stokes& Q, double q, double qm, bool first) {
        for (std::size_t k = 0; k < scene_.detectors.size(); ++k) {
          const PointDetector& det = scene_.detectors[k];
          const double facing = dot(ray.dir, det.normal);
          if (facing >= 0) continue;  // crossing from behind, or along the plane
          const double t = dot(det.position - ray.origin, det.normal) / facing;
          // A detector on a surface lies where the flight ends: allow for rounding there.
          if (!(t > 0 && t <= t_end * (1 + 1e-9) + 1e-12)) continue;
          const Vec3 offset = ray.origin + t * ray.dir - det.position;
          if (length_squared(offset) > det.radius * det.radius) continue;
          ++counters.contributions;
          const double inv_area = 1 / (std::numbers::pi * det.radius * det.radius);
          const double pol = pol_on ? Q.L[0] * inv_area : 0;
          const double scalar = scalar_on ? q * inv_area : 0;
          scores.pol[k] += pol;
          scores.scalar[k] += scalar;
          scores.reweighted[k] += qm * inv_area;
          if (first) scores.direct[k] += pol_on ? pol : scalar;
          scores.add_by_light(k, scores.current_light, pol_on ? pol : scalar);
        }
      },
      [](const Hit&, const Material&, const Vec3&, const Stokes&, double, double) {});
}

}  // namespace stokeslux
