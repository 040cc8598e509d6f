#pragma once
// The forward photon path shared by the local estimate and analog (direct) simulation:
// a history starts on a light (chosen in proportion to flux, uniform point, cosine-weighted
// direction, unpolarized weight Q_0 = total flux; a light at infinity: a direction from its
// radiance, a uniform point of the disc of the scene's bounding sphere facing it, and its
// polarization there) and follows the material's sampling from
// collision to collision, the Stokes weight through the interaction step and the scalar
// weight on the same path, with Russian roulette. The estimators differ only in what they
// score, given to the walk as callbacks (templates: no indirect call per collision):
//   on_emission(p0, primitive, light)           once, at the emission point
//   on_segment(ray, t_end, Q, q, qm, first)     for every flight, t_end = kInfinity if it
//                                               left the scene; first: straight from the light
//   on_collision(hit, material, d_in, Q, q, qm) at every collision, before sampling
// Thin sheets are collisions like any other: their null lobe carries the path on along its
// own direction, and the estimators' shadow rays pass them with their Mueller matrices.
// with Q the Stokes weight, q the scalar one and qm the reweighted model's
// (Scene::reweighted; 0 when off).

#include <algorithm>
#include <vector>

#include "core/rng.h"
#include "optics/interaction.h"
#include "results/results.h"
#include "scene/scene.h"
#include "transport/path_log.h"

namespace stokeslux {

// The body primitive of each light, -1 if it has none.
std::vector<int> light_primitives(const Scene& scene);

// A path from light `light_index` carrying `flux` (its own flux when every light starts a
// path of the history, the total when one light is picked in proportion to flux).
template <class OnEmission, class OnSegment, class OnCollision>
void forward_walk_from(const Scene& scene, const TransportOptions& options,
                       const std::vector<int>& light_primitive, int light_index, double flux,
                       Rng& rng, PathCounters& counters, OnEmission&& on_emission,
                       OnSegment&& on_segment, OnCollision&& on_collision) {
  const Light& light = scene.lights[light_index];
  const auto [u1, u2] = draw2(rng);
  Vec3 p0 = light.sample_point(u1, u2);
  double emission_weight;
  const auto [u3, u4] = draw2(rng);
  const Vec3 d0 = light.sample_direction(u3, u4, emission_weight);
  // A light at infinity: a point of the disc facing it across the scene's bounding sphere,
  // or of a line through a portal (scene/portals.h), which reweighs the history.
  if (light.at_infinity()) {
    if (scene.portals.empty()) {
      p0 = scene.infinite_emission_point(d0, u1, u2);
    } else {
      const auto [u5, u6] = draw2(rng);
      double portal_weight;
      p0 = scene.infinite_start(d0, u1, u2, u5, u6, portal_weight);
      emission_weight *= portal_weight;
    }
  }
  int prim = light_primitive[light_index];
  on_emission(p0, prim, light);
  log_path_event("emitted", p0, prim, -1, -1, flux * emission_weight, flux * emission_weight);

  const bool pol_on = options.polarized, scalar_on = options.scalar;
  Stokes Q = light.emitted(d0, flux * emission_weight);
  double q = flux * emission_weight;
  double reweight = options.reweighted ? 1.0 : 0.0;  // the reweighted model's weight / q
  if (q <= 0) return;
  Ray ray{p0, d0};
  for (int bounce = 0; bounce < options.max_bounces; ++bounce) {
    const Hit hit = scene.intersect(ray, prim);
    on_segment(ray, hit.found() ? hit.t : kInfinity, Q, q, q * reweight, bounce == 0);
    if (!hit.found()) {
      ++counters.leaked;
      log_path_event("left the scene", ray.origin + ray.dir);
      return;
    }
    // The back of a closed shape (unless it transmits) and material-less bodies absorb.
    if (scene.absorbs(hit)) {
      log_path_event("absorbed", hit.point, hit.primitive, hit.material);
      return;
    }
    ++counters.collisions;
    const Material& m = scene.materials[hit.material];
    const SurfaceFrame sf = hit.surface();
    on_collision(hit, m, ray.dir, Q, q, q * reweight);
    const auto [v1, v2, v3] = draw3(rng);
    const BxdfSample s = m.sample(sf, ray.dir, v1, v2, v3, TransportMode::flux);
    if (!s.valid) {
      log_path_event("absorbed", hit.point, hit.primitive, hit.material);
      return;
    }
    if (pol_on) Q = interact(Q, sf, s.direction, s.weight);
    q *= s.scalar_weight;
    log_path_event("collision", hit.point, hit.primitive, hit.material, s.lobe, Q.L[0], q);
    if (s.delta() && options.reweighted)
      reweight *= scene.reweighted.factor(hit.material, s.lobe, dot(ray.dir, sf.n));

    // The reweighted model rides on these paths too: the roulette must not end a path that
    // still carries much of its weight.
    const double throughput =
        std::max({pol_on ? Q.L[0] : 0.0, scalar_on ? q : 0.0, q * reweight}) / flux;
    if (throughput <= 0) return;
    if (bounce + 1 >= options.roulette_depth && throughput < options.roulette_threshold) {
      const double survive = throughput / options.roulette_threshold;
      if (rng.uniform() >= survive) {
        log_path_event("ended by Russian roulette", hit.point, hit.primitive);
        return;
      }
      for (double& x : Q.L)
        x /= survive;
      q /= survive;
    }
    ray = {hit.point, s.direction};
    prim = hit.primitive;
  }
  ++counters.truncated;
}

// One path from a light picked in proportion to flux (analog: the direct estimator).
template <class OnEmission, class OnSegment, class OnCollision>
void forward_walk(const Scene& scene, const TransportOptions& options,
                  const std::vector<int>& light_primitive, Rng& rng, PathCounters& counters,
                  OnEmission&& on_emission, OnSegment&& on_segment, OnCollision&& on_collision) {
  const int light = scene.pick_light(scene.lights.size() > 1 ? rng.uniform() : 0.0);
  forward_walk_from(scene, options, light_primitive, light, scene.total_flux(), rng, counters,
                    on_emission, on_segment, on_collision);
}

// The key of light k's own stream (Rng::derived) in a history with a Sobol' point.
inline std::uint64_t light_stream_key(std::size_t k) {
  return 0x6c69676874000000ULL + k;  // "light", then its index
}

// A path from every light, each carrying its own flux (stratified light selection: lights
// of equal flux add no selection noise). With one light, the same path as forward_walk.
// With a Sobol' point (simulation.sampler: rqmc) each light's path draws from a stream of its
// own that starts the point afresh under its own scramble: drawn one after another from the
// history's stream, the first light's path would take all of the point's dimensions (its
// start, direction and three bounces) and the others none. Independent histories keep
// drawing every path from the history's stream, as they always have.
template <class OnEmission, class OnSegment, class OnCollision>
void forward_walk_every_light(const Scene& scene, const TransportOptions& options,
                              const std::vector<int>& light_primitive, Rng& rng,
                              PathCounters& counters, OnEmission&& on_emission,
                              OnSegment&& on_segment, OnCollision&& on_collision) {
  if (scene.lights.size() == 1) {
    forward_walk_from(scene, options, light_primitive, 0, scene.total_flux(), rng, counters,
                      on_emission, on_segment, on_collision);
    return;
  }
  const bool own_streams = rng.on_point();
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    if (!own_streams) {
      forward_walk_from(scene, options, light_primitive, static_cast<int>(k), scene.lights[k].flux,
                        rng, counters, on_emission, on_segment, on_collision);
      continue;
    }
    Rng own = rng.derived(light_stream_key(k));
    forward_walk_from(scene, options, light_primitive, static_cast<int>(k), scene.lights[k].flux,
                      own, counters, on_emission, on_segment, on_collision);
  }
}

}  // namespace stokeslux
