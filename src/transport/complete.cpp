#include "transport/complete.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/fast_tls.h"
#include "core/sampling.h"

namespace stokeslux {

namespace {
// The range of balanced splits: below 1/16 a detector's specular part would rest on too few
// passes for its error to be estimated well; above 8 the pilot's variances are not trusted.
constexpr double kMinSplit = 1.0 / 16, kMaxSplit = 8;
// The least split of a detector whose dE the pilot could not measure (see balance()).
constexpr double kRarePathSplit = 1;

// Splits that reach a common relative error at every detector at the least work, for one
// quantity whose per-detector relative per-history variances are a (local part) and b (the
// specular part at one pass, whose squared relative mean is m). The run stops when every
// detector's relative error is below a target e: that takes n = x / e^2 histories with
// x >= a_k + v_k(s_k) for all k, at a cost per history of c_local + c_split sum_k s_k. The
// specular part's variance at s passes is v(s) = b / s for whole s, and (b + m) / s - m for
// a probability s < 1 (a pass scores 1 / s or nothing: its squared mean counts too). For a
// given x each detector takes the fewest passes that meet it; the x of least total cost
// x (c_local + c_split sum s_k) is found on a fine logarithmic grid (deterministic, and the
// cost is flat near it). Empty when nothing constrains.
std::vector<double> balanced_splits(const std::vector<double>& a, const std::vector<double>& b,
                                    const std::vector<double>& m, double c_local, double c_split) {
  double x_min = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    x_min = std::max(x_min, a[k] + b[k] / kMaxSplit);
  if (!(x_min > 0)) return {};
  const auto splits_for = [&](double x, std::vector<double>& s) {
    double sum = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double room = x - a[k];
      double sk = kMinSplit;
      if (b[k] > 0) sk = (b[k] + m[k]) / (room + m[k]);
      if (sk > 1) sk = std::ceil(b[k] / room);
      s[k] = std::clamp(sk, kMinSplit, kMaxSplit);
      sum += s[k];
    }
    return x * (c_local + c_split * sum);
  };
  std::vector<double> s(a.size()), best;
  double best_cost = kInfinity;
  for (int i = 0; i <= 400; ++i) {
    const double cost = splits_for(x_min * std::pow(10.0, i / 100.0), s);
    if (cost < best_cost) {
      best_cost = cost;
      best = s;
    }
  }
  return best;
}

// The work done so far, in rays cast: collisions, shadow rays, and mirror-tree node tests at
// about a third of a ray each (measured with perf on a glossy 10^4-triangle ball: 40 ns a
// node test, 135 ns a ray). Counts, not clocks: the balance stays reproducible.
std::uint64_t work(const PathCounters& c) {
  return c.collisions + c.shadow_rays + c.mirror_nodes / 3;
}

// Whether some surface (a primitive or a mesh triangle) has a delta or null lobe: without
// one the specular part is empty. Materials no surface uses do not count.
bool has_specular_surface(const Scene& scene) {
  const auto specular = [&](int m) {
    return m >= 0 && (scene.materials[m].has_delta() || scene.materials[m].has_null());
  };
  for (const Primitive& p : scene.primitives)
    if (specular(p.material)) return true;
  for (const TriangleMesh& mesh : scene.meshes)
    if (std::any_of(mesh.materials.begin(), mesh.materials.end(), specular)) return true;
  return false;
}

// A walk's first segment from a detector: a cosine-weighted direction, the detector's
// importance for light arriving along its reverse (cos / pdf = pi) with its scalar twin,
// and how far it has got: past the thin sheets it crossed, each passed with its matrix (as
// the local estimate's shadow rays pass them).
struct DetectorRay {
  Vec3 dir;
  Importance imp;
  double imp_scalar = std::numbers::pi;
  Vec3 origin;
  int prim = -1;
  double travelled = 0;
  // Without `importance` the importance's frame waits for set_importance() (a near pass
  // needs it only where its ray ends in the near field).
  DetectorRay(const PointDetector& det, Rng& rng, bool importance = true) : origin(det.position) {
    const auto [u1, u2] = draw2(rng);
    dir = sample_cosine_hemisphere(det.normal, u1, u2);
    if (importance) set_importance(det);
  }
  void set_importance(const PointDetector& det) {
    imp = {{std::numbers::pi, 0, 0, 0}, make_frame(-dir, det.normal)};
  }
  Hit next(const Scene& scene) const { return scene.intersect({origin, dir}, prim); }
  // On through the thin sheet `hit` found (material m, frame sf).
  void cross(const Hit& hit, const Material& m, const SurfaceFrame& sf, bool polarized) {
    const LobeValue through = m.null_transmission(sf, -dir);
    if (polarized) imp = interact_adjoint(imp, sf, -dir, through.m);
    imp_scalar *= through.scalar;
    origin = hit.point;
    prim = hit.primitive;
    travelled += hit.t;
  }
};

}  // namespace

std::vector<double> near_field_radii(const Scene& scene, double setting) {
  std::vector<double> radius(scene.detectors.size(), setting > 0 ? setting : 0.0);
  if (setting >= 0) return radius;
  // 64 cosine-distributed directions on an 8 x 8 grid of strata: the distances to the
  // first surface the detector sees, and as many behind it. Any radius is unbiased; this
  // one aims at where the local estimate's 1 / r^2 hurts: surfaces far nearer than most
  // of the room.
  constexpr int kSide = 8;
  // The distance beyond which a quarter of the view about `normal` lies (infinite where
  // more than a quarter of the rays leave the scene), and, where `diffuse`, the distances
  // of the non-delta surfaces hit.
  const auto scale = [&](const Vec3& origin, const Vec3& normal, std::vector<double>* diffuse) {
    std::vector<double> d;
    for (int i = 0; i < kSide; ++i)
      for (int j = 0; j < kSide; ++j) {
        const Vec3 dir = sample_cosine_hemisphere(normal, (i + 0.5) / kSide, (j + 0.5) / kSide);
        const Hit hit = scene.intersect({origin, dir}, -1);
        d.push_back(hit.found() ? hit.t : kInfinity);
        if (diffuse && hit.found() && hit.material >= 0 &&
            scene.materials[hit.material].has_nondelta())
          diffuse->push_back(hit.t);
      }
    std::sort(d.begin(), d.end());
    return d[(3 * d.size()) / 4];
  };
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    const PointDetector& det = scene.detectors[k];
    if (det.luminance()) continue;
    std::vector<double> diffuse;
    // The room's scale: the upper quartile, not the median (in a corner half the view is
    // the two walls beside the detector, and the median would be theirs); and the larger
    // of the view's and the view behind (a detector facing a wall a hand's width away sees
    // nothing but that wall, which is then all near), where the room is closed behind it.
    const double front = scale(det.position, det.normal, &diffuse);
    const double back = scale(det.position, -det.normal, nullptr);
    const double r = kNearFieldShare * (std::isfinite(back) ? std::max(front, back) : front);
    // Only a near surface the local estimate scores from (a non-delta lobe) needs the pass:
    // mirrors and glass nearby leave the pure local estimate.
    const bool near_diffuse =
        std::any_of(diffuse.begin(), diffuse.end(), [r](double t) { return t < r; });
    if (std::isfinite(r) && near_diffuse) radius[k] = r;
  }
  return radius;
}

CompleteEstimator::CompleteEstimator(const Scene& scene, const TransportOptions& options)
    : scene_(scene),
      options_(options),
      local_(scene, options),
      walker_(scene, options),
      split_(scene.detectors.size(), options.specular_split > 0 ? options.specular_split : 1),
      stream_keys_(detector_stream_keys(scene.detectors)),
      specular_part_(has_specular_surface(scene)),
      point_images_(scene.detectors.size()) {
  near_radius_ = near_field_radii(scene, options.near_field_radius);
  for (std::size_t k = 0; k < scene.detectors.size(); ++k)
    if (scene.detectors[k].luminance()) near_radius_[k] = 0;
  local_.leave_out_near_fields(near_radius_);
  // Nothing else to do per detector without pinholes, mirror images or a specular part.
  per_detector_ = specular_part_ || walker_.uses_images() ||
                  std::any_of(scene.detectors.begin(), scene.detectors.end(),
                              [](const PointDetector& d) { return d.luminance(); });
  // Light arriving at a near-field vertex by a delta lobe (a mirror, a pane) has no light
  // vertex to come from: such scenes keep the walk on.
  shared_near_ = !specular_part_ && std::any_of(near_radius_.begin(), near_radius_.end(),
                                                [](double r) { return r > 0; });
  if (!walker_.uses_images()) return;
  Rng unused(0, 0);
  PathCounters counters;
  if (scene.lights.size() > 1)
    point_images_by_light_.assign(scene.detectors.size(),
                                  std::vector<double>(scene.lights.size(), 0.0));
  for (std::size_t k = 0; k < scene.detectors.size(); ++k) {
    const PointDetector& det = scene.detectors[k];
    if (det.luminance()) continue;
    WalkScore& image = point_images_[k];
    if (!point_images_by_light_.empty()) image.by_light = point_images_by_light_[k].data();
    walker_.connect_via_mirrors(det.position, -1, det.normal, detector_response(det.normal), unused,
                                image, options.reweighted ? 1.0 : 0.0, counters,
                                BackwardWalker::Images::point_lights);
    image.by_light = nullptr;
  }
}

void CompleteEstimator::trace(Rng& history_rng, HistoryScores& scores,
                              PathCounters& counters) const {
  const std::uint64_t work0 = work(counters);
  std::uint64_t work_split = 0;
  // The forward path draws from the history's stream; each detector's walks from one of
  // their own (keyed by the detector), derived from the stream's state before the path.
  const Rng history_start = history_rng;
  STOKESLUX_FAST_TLS thread_local std::vector<LightVertex> vertices;
  local_.trace(history_rng, scores, counters, shared_near_ ? &vertices : nullptr);
  scores.local_pol = scores.pol;
  scores.local_scalar = scores.scalar;
  // The near fields' light belongs to the local part (the local estimate counts it where
  // it runs alone): a walk of its own per detector, on a stream of its own.
  for (std::size_t k = 0; k < scene_.detectors.size(); ++k)
    if (near_radius_[k] > 0) {
      Rng rng = history_start.derived(stream_keys_[k] ^ 0x6e656172ULL);  // "near"
      near_pass(k, rng, scores, counters, shared_near_ ? &vertices : nullptr);
    }
  std::fill(scores.split_pol.begin(), scores.split_pol.end(), 0.0);
  std::fill(scores.split_scalar.begin(), scores.split_scalar.end(), 0.0);
  for (std::size_t k = 0; per_detector_ && k < scene_.detectors.size(); ++k) {
    const PointDetector& det = scene_.detectors[k];
    Rng rng = history_start.derived(stream_keys_[k]);
    if (det.luminance()) {
      // The local estimate cannot see a pinhole: its whole luminance is a backward walk.
      WalkScore look;
      look.by_light = scores.light_row(k);
      walker_.look(det, rng, look, counters);
      add_walk_score(look, k, scores);
      continue;
    }
    if (walker_.uses_images()) {
      // Mirror images: lights seen through chains of planar specular facets; those of the
      // point-like lights are the constant computed once.
      WalkScore image = point_images_[k];
      if (double* row = scores.light_row(k)) {
        for (std::size_t j = 0; j < point_images_by_light_[k].size(); ++j)
          row[j] += point_images_by_light_[k][j];
        image.by_light = row;
      }
      walker_.connect_via_mirrors(det.position, -1, det.normal, detector_response(det.normal), rng,
                                  image, options_.reweighted ? 1.0 : 0.0, counters,
                                  BackwardWalker::Images::area_lights);
      scores.pol[k] += image.pol;
      scores.scalar[k] += image.scalar;
      scores.reweighted[k] += image.reweighted;
    }
    // split_k passes: the whole part, a fraction of it with that probability. Without a
    // delta or null lobe in the scene the part is empty: no pass.
    if (!specular_part_) continue;
    const double s = split_[k];
    const double whole = std::floor(s);
    const int passes = static_cast<int>(whole) + (s > whole && rng.uniform() < s - whole ? 1 : 0);
    const std::uint64_t before = work(counters);
    for (int pass = 0; pass < passes; ++pass)
      specular_pass(k, 1 / s, rng, scores, counters);
    work_split += work(counters) - before;
    counters.split_passes += passes;
  }
  counters.split_work += work_split;
  counters.local_work += work(counters) - work0 - work_split;
}

void CompleteEstimator::specular_pass(std::size_t k, double weight, Rng& rng, HistoryScores& scores,
                                      PathCounters& counters) const {
  DetectorRay ray(scene_.detectors[k], rng);
  const Vec3& dir = ray.dir;
  // Thin sheets in front of the detector are crossed; the first other surface ends the
  // search.
  for (int crossing = 0; crossing < 64; ++crossing) {
    const Hit hit = ray.next(scene_);
    if (!hit.found() || scene_.absorbs(hit)) break;
    const Material& m = scene_.materials[hit.material];
    if (!m.has_delta() && !m.has_null()) break;
    ++counters.collisions;
    const SurfaceFrame sf = hit.surface();
    for (int j = 0; j < m.count; ++j) {
      const unsigned flags = m.lobe_flags(j);
      if (m.share[j] <= 0 || !(flags & kDelta) || (flags & kNull)) continue;
      // Forced delta lobe (reflection or refraction): its share times its own matrix.
      const BxdfSample smp = m.forced_lobe(j, sf, dir, 0, 0, TransportMode::radiance);
      if (smp.scalar_weight <= 0 && smp.weight(0, 0) <= 0) continue;
      WalkState s;
      s.origin = hit.point;
      s.primitive = hit.primitive;
      s.dir = smp.direction;
      if (options_.polarized) s.pol = interact_adjoint(ray.imp, sf, -smp.direction, smp.weight);
      s.scalar = ray.imp_scalar * smp.scalar_weight;
      s.delta = true;
      // The detector connected by images: a planar reflection is the chain's first link.
      s.chain = flags & kReflection && scene_.planar(hit.primitive) ? 1 : -1;
      if (options_.reweighted)
        s.reweight = scene_.reweighted.factor(hit.material, j, dot(dir, sf.n));
      WalkScore score;
      score.by_light = scores.light_row(k);
      score.by_light_weight = weight;
      walker_.walk(s, rng, score, counters);
      scores.pol[k] += weight * score.pol;
      scores.scalar[k] += weight * score.scalar;
      scores.split_pol[k] += weight * score.pol;
      scores.split_scalar[k] += weight * score.scalar;
      scores.reweighted[k] += weight * score.reweighted;
    }
    if (!m.has_null()) break;
    ray.cross(hit, m, sf, options_.polarized);
  }
}

void CompleteEstimator::near_pass(std::size_t k, Rng& rng, HistoryScores& scores,
                                  PathCounters& counters,
                                  const std::vector<LightVertex>* vertices) const {
  const bool pol_on = options_.polarized;
  DetectorRay ray(scene_.detectors[k], rng, false);
  const Vec3& dir = ray.dir;
  // Thin sheets are crossed; the first other surface is the last vertex, if it lies in
  // the near field.
  for (int crossing = 0; crossing < 64; ++crossing) {
    const Hit hit = ray.next(scene_);
    if (!hit.found() || ray.travelled + hit.t >= near_radius_[k] || scene_.absorbs(hit)) return;
    if (crossing == 0) ray.set_importance(scene_.detectors[k]);
    const Material& m = scene_.materials[hit.material];
    const SurfaceFrame sf = hit.surface();
    ++counters.collisions;
    if (!m.has_nondelta()) {
      if (!m.has_null()) return;
      ray.cross(hit, m, sf, pol_on);
      continue;
    }
    // What the local estimate would have scored from this vertex: its non-delta lobes'
    // light.
    WalkScore score;
    score.by_light = scores.light_row(k);
    if (!vertices) {
      light_from_vertex(hit, m, sf, dir, ray.imp, ray.imp_scalar, rng, score, counters);
    } else {
      // Shared light paths (complete.h): the lights by next-event estimation alone, the
      // history's light vertices beyond r_min, and the light whose last vertex lies nearer
      // from a direction drawn here.
      light_from_vertex(hit, m, sf, dir, ray.imp, ray.imp_scalar, rng, score, counters, false);
      const double r_min = kSharedNearShare * near_radius_[k];
      gather_light_vertices(hit, m, sf, dir, ray.imp, ray.imp_scalar, r_min, *vertices, score,
                            counters);
      const auto [v1, v2, v3] = draw3(rng);
      const BxdfSample smp = m.sample(sf, dir, v1, v2, v3, TransportMode::radiance);
      if (smp.valid && !smp.delta()) {
        const Hit next = scene_.intersect({hit.point, smp.direction}, hit.primitive);
        if (next.found() && next.t < r_min && !scene_.absorbs(next)) {
          ++counters.collisions;
          const Importance imp =
              pol_on ? interact_adjoint(ray.imp, sf, -smp.direction, smp.weight) : Importance{};
          light_from_vertex(next, scene_.materials[next.material], next.surface(), smp.direction,
                            imp, ray.imp_scalar * smp.scalar_weight, rng, score, counters);
        }
      }
    }
    for (auto* e : {&scores.pol, &scores.local_pol})
      (*e)[k] += score.pol;
    for (auto* e : {&scores.scalar, &scores.local_scalar})
      (*e)[k] += score.scalar;
    scores.reweighted[k] += score.reweighted;
    return;
  }
}

void CompleteEstimator::light_from_vertex(const Hit& hit, const Material& m, const SurfaceFrame& sf,
                                          const Vec3& dir, const Importance& imp, double imp_scalar,
                                          Rng& rng, WalkScore& score, PathCounters& counters,
                                          bool walk_on) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const double reweight = options_.reweighted ? 1.0 : 0.0;
  const Vec3 d_out = -dir;
  walker_.connect_to_light<Importance>(
      hit.point, hit.primitive, sf.n,
      [&](const Vec3& d_in, Importance& i, double& sc) {
        const LobeValue f = m.eval(sf, d_in, d_out);
        if (pol_on) i = interact_adjoint(imp, sf, d_in, f.m);
        if (scalar_on) sc = imp_scalar * f.scalar;
      },
      // Without the walk on nothing else finds a light from here: weight 1.
      [&](const Vec3& d_in) { return walk_on ? m.pdf(sf, dir, -d_in) : 0.0; }, rng, score, reweight,
      counters);
  if (!walk_on) return;
  const auto [v1, v2, v3] = draw3(rng);
  const BxdfSample smp = m.sample(sf, dir, v1, v2, v3, TransportMode::radiance);
  if (!smp.valid || smp.delta() || (smp.flags & kNull)) return;
  WalkState s;
  s.origin = hit.point;
  s.primitive = hit.primitive;
  s.dir = smp.direction;
  if (pol_on) s.pol = interact_adjoint(imp, sf, -smp.direction, smp.weight);
  s.scalar = imp_scalar * smp.scalar_weight;
  s.pdf = m.pdf(sf, dir, smp.direction);
  s.normal = sf.n;
  s.chain = 0;  // this vertex connected by mirror images itself
  s.reweight = reweight;
  walker_.walk(s, rng, score, counters);
}

void CompleteEstimator::gather_light_vertices(const Hit& hit, const Material& m,
                                              const SurfaceFrame& sf, const Vec3& dir,
                                              const Importance& imp, double imp_scalar,
                                              double r_min,
                                              const std::vector<LightVertex>& vertices,
                                              WalkScore& score, PathCounters& counters) const {
  const bool pol_on = options_.polarized, scalar_on = options_.scalar;
  const bool lambertian = m.lambertian_only();
  const double f_lambert = m.brdf_lambert();
  const double seen_side = dot(dir, sf.n);  // light towards the detector leaves against dir
  const double r2_min = r_min * r_min;
  for (const LightVertex& z : vertices) {
    Vec3 w = hit.point - z.point;  // the light's direction of travel, z to y
    const double d2 = length_squared(w);
    if (!(d2 >= r2_min) || d2 == 0) continue;
    w = w / std::sqrt(d2);
    const double cos_y = dot(w, sf.n);
    // A Lambertian vertex reflects towards the detector only light arriving on its side.
    if (lambertian && cos_y * seen_side <= 0) continue;
    double pol = 0, scalar = 0;
    const double g = std::fabs(cos_y) / d2;
    if (lambertian && z.lambertian) {
      // Depolarized both ways: intensities alone.
      const double cos_z = dot(w, z.sf.n);
      if (cos_z * z.side >= 0) continue;
      pol = pol_on ? imp.first() * f_lambert * z.pol_out * std::fabs(cos_z) * g : 0;
      scalar = scalar_on ? imp_scalar * f_lambert * z.scalar_out * std::fabs(cos_z) * g : 0;
    } else {
      Stokes sent;
      double sent_scalar = 0;
      if (!light_sent(scene_, z, w, pol_on, scalar_on, sent, sent_scalar)) continue;
      const LobeValue f = m.eval(sf, w, -dir);
      if (pol_on) pol = measure(interact_adjoint(imp, sf, w, f.m), sent) * g;
      scalar = scalar_on ? imp_scalar * f.scalar * sent_scalar * g : 0;
    }
    if (pol == 0 && scalar == 0) continue;
    ++counters.shadow_rays;
    if (scene_.occluded(z.point, hit.point, z.primitive)) continue;
    ++counters.contributions;
    score.pol += pol;
    score.scalar += scalar;
    score.reweighted += scalar * z.ratio;
    score.credit(z.light, pol_on ? pol : scalar);
  }
}

void CompleteEstimator::balance(const TallyArray& tallies, std::uint64_t n,
                                const PathCounters& counters) {
  if (options_.specular_split > 0 || n < 2 || counters.split_passes == 0) return;
  const double c_local = static_cast<double>(counters.local_work) / static_cast<double>(n);
  const double c_split =
      static_cast<double>(counters.split_work) / static_cast<double>(counters.split_passes);
  // Balanced for the primary quantity (E_pol, else E_scalar). dE, what users read, has
  // most of its variance in the specular part where walls are glossy: fewer passes than
  // one must not more than double its per-history variance there, whatever E_pol gains.
  // The rest is the local part and the mirror images, which are not split.
  const std::size_t n_det = split_.size();
  std::vector<double> a(n_det, 0), b(n_det, 0), m(n_det, 0), floor(n_det, kMinSplit);
  // total_mean: with the part computed exactly (TallyArray::offset).
  const auto parts = [n](const SampleSum& total, double total_mean, const SampleSum& rest,
                         const SampleSum& split, double& a_k, double& b_k, double& m_k) {
    // A quantity known to better than its own size counts; one lost in its noise (or zero,
    // as dE without specular surfaces) does not steer the balance.
    const double mean = std::fabs(total_mean);
    if (!(mean > 0) || total.standard_error(n) > 0.5 * mean) return false;
    const auto rel_variance = [&](const SampleSum& x) {
      const double r = x.standard_error(n) / mean;
      return r * r * static_cast<double>(n);
    };
    a_k = rel_variance(rest);
    b_k = rel_variance(split);
    m_k = split.mean(n) / mean * (split.mean(n) / mean);
    return true;
  };
  for (std::size_t k = 0; k < n_det; ++k) {
    const auto t = [&](Channel c) -> const SampleSum& { return tallies.sum(k, c); };
    const Channel pc = options_.polarized ? Channel::pol : Channel::scalar;
    const SampleSum& primary = t(pc);
    const double e = std::fabs(tallies.mean(k, pc, n));
    parts(primary, e, t(Channel::rest), t(Channel::split), a[k], b[k], m[k]);
    if (!(options_.polarized && options_.scalar)) continue;
    // No dE to protect where the pilot bounds it (4 standard errors) below a millionth of
    // the illuminance: rounding, not polarization (one reflection, or no specular path).
    const double d = t(Channel::split_diff).mean(n),
                 d_err = t(Channel::split_diff).standard_error(n);
    if (std::fabs(d) + 4 * d_err < 1e-6 * e) continue;
    // (b + m) / s - m = 2 b at s = (b + m) / (2 b + m). A dE the pilot could not yet
    // measure rests on rare paths (a light hit after several reflections): those keep
    // every pass, or its error would rest on too few of them.
    double ad = 0, bd = 0, md = 0;
    floor[k] = parts(t(Channel::diff), tallies.mean(k, Channel::diff, n), t(Channel::rest_diff),
                     t(Channel::split_diff), ad, bd, md) &&
                       bd > 0
                   ? (bd + md) / (2 * bd + md)
                   : kRarePathSplit;
  }
  const std::vector<double> balanced = balanced_splits(a, b, m, c_local, c_split);
  for (std::size_t k = 0; k < n_det; ++k) {
    const double s = balanced.empty() ? kMinSplit : balanced[k];
    split_[k] = std::clamp(std::max(s, floor[k]), kMinSplit, kMaxSplit);
  }
}

void CompleteEstimator::restore_balance(const std::vector<double>& state) {
  const double most = std::max(kMaxSplit, options_.specular_split);
  if (state.size() != split_.size() || !std::all_of(state.begin(), state.end(), [most](double s) {
        return std::isfinite(s) && s > 0 && s <= most;
      }))
    throw std::invalid_argument("the specular splits do not fit this scene");
  split_ = state;
}

}  // namespace stokeslux
