#include "transport/backward_walk.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/luminous_openings.h"
#include "transport/path_log.h"

namespace stokeslux {

template <class I>
void BackwardWalker::advance(WalkStateT<I>& s, const Hit& hit, const Material& m,
                             const SurfaceFrame& sf, const BxdfSample& smp) const {
  if (options_.polarized) s.pol = interact_adjoint(s.pol, sf, -smp.direction, smp.weight);
  s.scalar *= smp.scalar_weight;
  log_path_event("vertex (detector walk)", hit.point, hit.primitive, hit.material, smp.lobe,
                 s.pol.first(), s.scalar);
  if (smp.delta() && s.reweight > 0)
    s.reweight *= scene_.reweighted.factor(hit.material, smp.lobe, dot(s.dir, sf.n));
  if (smp.flags & kNull) {
    // Through a thin sheet: the direction, its density and what kind of light this is
    // (direct or not) stay those of the last real vertex.
    s.travelled += hit.t;
  } else {
    if (!smp.delta()) s.sees_openings = false;
    if (!smp.delta())
      s.chain = 0;  // this vertex connected by images itself
    else if (s.chain >= 0 && smp.flags & kReflection && scene_.planar(hit.primitive))
      ++s.chain;
    else
      s.chain = -1;
    s.delta = smp.delta();
    s.pdf = smp.delta() ? 0 : m.pdf(sf, s.dir, smp.direction);
    s.travelled = 0;
    s.normal = sf.n;
    s.from_detector = false;
  }
  s.origin = hit.point;
  s.primitive = hit.primitive;
  s.dir = smp.direction;
}

template <class I>
void BackwardWalker::walk(WalkStateT<I> s, Rng& rng, WalkScore& score, PathCounters& counters,
                          int first_bounce) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const auto carried = [&] {
    return std::max(
        {pol_on ? s.pol.first() : 0.0, scalar_on ? s.scalar : 0.0, s.scalar * s.reweight});
  };
  // What the walk carries: the scale of what it can find, against which its roulettes
  // measure it. A pinhole's view through its first surfaces of delta lobes only (a mirror,
  // a window pane: WalkStateT::delta_splits) is what the pixel sees, so there the scale
  // follows the importance those lobes leave, up to the first vertex with a non-delta lobe.
  double start = carried();
  if (start <= 0) return;
  int diffuse_vertices = 0;  // vertices with a non-delta lobe met so far
  log_path_event("detector walk, from its first hit", s.origin, s.primitive, -1, -1, s.pol.first(),
                 s.scalar);
  for (int bounce = first_bounce; bounce < options_.max_bounces; ++bounce) {
    const Hit hit = scene_.intersect({s.origin, s.dir}, s.primitive);
    if (s.sees_openings && !scene_.opening_lights.empty()) {
      // A luminaire's opening in front of the surface hit: its luminance, and the path
      // ends there (the opening hides what is behind it).
      const OpeningHit seen = hit_opening(
          scene_, s.origin, s.dir, hit.found() ? hit.t : std::numeric_limits<double>::infinity());
      if (seen.light >= 0) {
        add_seen_light(s, seen.light, opening_luminance(scene_.lights[seen.light], -s.dir), 1.0,
                       score, counters);
        log_path_event("saw a luminous opening (camera walk)", s.origin + seen.t * s.dir);
        return;
      }
    }
    if (!hit.found()) {
      ++counters.leaked;
      log_path_event("left the scene (detector walk)", s.origin + s.dir);
      // Towards the lights at infinity (no mirror images of them: an escape always counts).
      if (!scene_.infinite_lights.empty()) add_escape(s, score, counters);
      return;
    }
    // A short chain of planar specular reflections since the last connecting point belongs
    // to the mirror images (BackwardWalker::connect_via_mirrors), not to this hit.
    const bool by_images = s.chain >= 1 && s.chain <= options_.specular_chain_depth;
    if (hit.light >= 0 && hit.front && !by_images) {
      // The walk found a light; next-event estimation could have found it too unless the
      // last direction came from a delta lobe. Thin sheets on the way are crossed by both
      // strategies, so the light's density is measured from the last other vertex.
      const Light& light = scene_.lights[hit.light];
      const double cos_light = -dot(s.dir, light.normal);
      const double r = s.travelled + hit.t;
      const Vec3 vertex = s.origin - s.travelled * s.dir;
      const double pdf_light =
          scene_.light_pdf_area(hit.light, vertex, s.normal) * r * r / cos_light;
      const double w = s.delta ? 1.0 : mis_weight(s.pdf, pdf_light);
      add_seen_light(s, hit.light, light.radiance(), w, score, counters);
    }
    if (scene_.absorbs(hit)) {
      log_path_event("absorbed (detector walk)", hit.point, hit.primitive, hit.material);
      return;
    }
    ++counters.collisions;
    const Material& m = scene_.materials[hit.material];
    if (diffuse_vertices == 0 && s.delta_splits > 0) start = carried();
    const SurfaceFrame sf = hit.surface();
    const Vec3 d_out = -s.dir;  // the light leaves this vertex towards the previous one
    if (m.has_nondelta()) {
      const auto response = [&](const Vec3& d_in, I& imp, double& sc) {
        const LobeValue f = m.eval(sf, d_in, d_out);
        if (pol_on) imp = interact_adjoint(s.pol, sf, d_in, f.m);
        if (scalar_on) sc = s.scalar * f.scalar;
      };
      // Next-event estimation: at the walk's first vertices to each point-like light for
      // certain where there are few (kEveryPointLight), the sampled strategy then for the
      // others only.
      const double pol_before = score.pol, scalar_before = score.scalar;
      const bool every_point_light = diffuse_vertices < kEveryPointLightVertices &&
                                     !scene_.point_like_lights.empty() &&
                                     scene_.point_like_lights.size() <= kEveryPointLight;
      if (every_point_light)
        connect_to_every_point_light<I>(hit.point, hit.primitive, sf.n, response, score, s.reweight,
                                        counters);
      connect_to_sampled_light<I>(
          hit.point, hit.primitive, sf.n, response,
          [&](const Vec3& d_in) { return m.pdf(sf, s.dir, -d_in); }, rng, score, s.reweight,
          counters, every_point_light);
      // What next-event estimation found here: the reference of the chains' own roulette.
      const double found = std::max({0.0, score.pol - pol_before, score.scalar - scalar_before});
      // Mirror images (connect_via_mirrors): at the walk's first vertex with a non-delta lobe
      // always; further on,
      // a Russian roulette of their own, made with the path's throughput as the chance and
      // weighted by its inverse. A vertex tries every chain of facets to every light (in the
      // office camera 52 chains per pixel sample, 70 % of its time), while past the first
      // vertex their light is a small part of what the path carries; with the throughput as
      // the chance, what the roulette adds to the variance is bounded by t (1 - t) of the
      // start's square. Then each chain has a roulette of its own, against `found` (a chain
      // whose light is under a tenth of it: BackwardWalker::kChainShare). Measured in
      // docs/cameras.md.
      if (images_) {
        const double q = diffuse_vertices == 0 ? 1.0 : std::min(1.0, carried() / start);
        if (q >= 1 || rng.uniform() < q)
          connect_via_mirrors<I>(
              hit.point, hit.primitive, sf.n,
              [&](const Vec3& d_in, I& imp, double& sc) {
                response(d_in, imp, sc);
                if (q < 1) {
                  imp.scale(1 / q);
                  sc /= q;
                }
              },
              rng, score, s.reweight, counters, Images::all, found);
      }
    }
    const auto [u1, u2, u3] = draw3(rng);
    if (m.has_nondelta()) ++diffuse_vertices;
    if (s.delta_splits > 0 && diffuse_vertices == 0 && !m.has_nondelta()) {
      // A pinhole's view meeting a surface of delta lobes only (a pane: reflection and
      // transmission) follows each lobe with its whole weight instead of choosing one by
      // its albedo: the choice's variance (a window's reflection chosen 8 % of the time)
      // is gone for a second walk, each on from here as a walk of its own.
      const auto chance = m.choices(sf, s.dir);
      if (std::count_if(chance.begin(), chance.end(), [](double c) { return c > 0; }) >= 2) {
        for (int k = 0; k < Material::kMaxLobes; ++k) {
          if (!(chance[k] > 0)) continue;
          const BxdfSample smp = m.forced_lobe(k, sf, s.dir, u1, u2, TransportMode::radiance);
          if (!smp.valid) continue;
          WalkStateT<I> branch = s;
          --branch.delta_splits;
          advance(branch, hit, m, sf, smp);
          walk(branch, rng, score, counters, bounce + 1);
        }
        return;
      }
      --s.delta_splits;  // one lobe (a mirror): the view goes on
    }
    const BxdfSample smp = m.sample(sf, s.dir, u1, u2, u3, TransportMode::radiance);
    if (!smp.valid) return;
    advance(s, hit, m, sf, smp);

    const double throughput = carried() / start;
    if (throughput <= 0) return;
    if (bounce + 1 >= options_.roulette_depth && throughput < options_.roulette_threshold) {
      const double survive = throughput / options_.roulette_threshold;
      if (rng.uniform() >= survive) return;
      s.pol.scale(1 / survive);
      s.scalar /= survive;
    }
  }
  ++counters.truncated;
}

template <class I>
void BackwardWalker::add_seen_light(const WalkStateT<I>& s, int light, double radiance, double w,
                                    WalkScore& score, PathCounters& counters) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const double pol =
      pol_on ? score.add_reading(s.pol, scene_.lights[light].emitted(-s.dir, radiance), w) : 0;
  const double scalar = scalar_on ? s.scalar * radiance * w : 0;
  score.scalar += scalar;
  score.reweighted += scalar * s.reweight;
  score.credit(light, pol_on ? pol : scalar);
  ++counters.contributions;
  if (s.from_detector) score.direct += pol_on ? pol : scalar;
}

template <class I>
void BackwardWalker::look_from(const Vec3& origin, const Vec3& dir, const I& importance, Rng& rng,
                               WalkScore& score, PathCounters& counters, bool sees_openings) const {
  WalkStateT<I> s;
  s.sees_openings = sees_openings;
  s.origin = origin;
  s.dir = dir;
  s.pol = importance;
  s.scalar = 1;
  s.delta = true;
  s.from_detector = true;
  s.chain = -1;  // no mirror images from a pinhole: specular chains are found by hitting
  s.reweight = options_.reweighted ? 1.0 : 0.0;
  s.delta_splits = kDeltaSplits;
  walk(s, rng, score, counters);
}

void BackwardWalker::look(const PointDetector& det, Rng& rng, WalkScore& score,
                          PathCounters& counters) const {
  // The Stokes frame's reference: the world's z axis projected (x where they are parallel).
  const Vec3 ref = std::fabs(det.normal.z) < 0.999 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  look_from(det.position, det.normal, Importance{{1, 0, 0, 0}, make_frame(-det.normal, ref)}, rng,
            score, counters);
}

void BackwardWalker::look_pixel(const Vec3& origin, const Vec3& dir, const Frame& frame, Rng& rng,
                                WalkScore& score, PathCounters& counters) const {
  FullImportance identity;  // the pixel reads all four components
  identity.frame = frame;
  for (int i = 0; i < 4; ++i)
    identity.rows[i][i] = 1;
  look_from(origin, dir, identity, rng, score, counters, /*sees_openings=*/true);
}

template void BackwardWalker::walk(WalkStateT<Importance>, Rng&, WalkScore&, PathCounters&,
                                   int) const;
template void BackwardWalker::walk(WalkStateT<FullImportance>, Rng&, WalkScore&, PathCounters&,
                                   int) const;

}  // namespace stokeslux
