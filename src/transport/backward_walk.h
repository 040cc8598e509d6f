#pragma once
// Paths traced from a detector back towards the lights (the adjoint walk shared by the
// backward and complete estimators). At every non-delta vertex the walk connects to a
// point on a light (next-event estimation); a light hit by the walk itself also counts;
// the two are combined by multiple importance sampling (power heuristic). Through delta
// (specular) vertices only the walk can find the light, with full weight. The polarized
// transport carries an importance row (optics/interaction.h); the scalar importance rides
// along the same path.

#include "core/rng.h"
#include "optics/interaction.h"
#include "results/history.h"
#include "results/results.h"
#include "scene/scene.h"

namespace stokeslux {

// The open end of a backward path: the walk leaves `origin` along `dir`. I: the polarized
// importance, one row (a detector reads intensity) or all four (FullImportance: a camera's
// pixel reads the Stokes vector).
template <class I>
struct WalkStateT {
  Vec3 origin;
  int primitive = -1;  // the primitive origin lies on (-1: a detector in the open)
  Vec3 dir;            // tracing direction; the light travels along -dir
  I pol;               // pol.frame.dir == -dir
  double scalar = 0;
  double pdf = 0;              // solid-angle density dir was sampled with; unused after a delta
  bool delta = false;          // dir came from a delta lobe (no MIS partner)
  bool from_detector = false;  // the first segment: what it finds is direct light
  double travelled = 0;        // distance since the last vertex that was not a thin sheet
                               // (the light's density for MIS is measured from there)
  Vec3 normal;  // that vertex's normal (the detector's at the start): where next-event
                // estimation chose among the lights (Scene::light_choice)
  // Planar specular reflections since the last point that connected by mirror images (a
  // detector or a non-delta vertex); -1 once anything else (refraction, a curved mirror)
  // intervened. An area light hit with 1 <= chain <= specular_chain_depth is skipped: the
  // images counted that path.
  int chain = -1;
  double reweight = 0;  // the reweighted model's importance / the scalar one (0: off)
  // A camera's walk that has met only delta lobes: it sees point-like lights' luminous
  // openings (scene/luminous_openings.h), which no other path may count.
  bool sees_openings = false;
  // A pinhole's view (cameras, luminance detectors): how many more surfaces of delta lobes
  // only (a pane, a mirror) it follows as what the pixel sees, each lobe of a pane with its
  // whole weight instead of choosing one (BackwardWalker::walk). 0: any other walk.
  int delta_splits = 0;
};
using WalkState = WalkStateT<Importance>;

struct WalkScore {
  double pol = 0, scalar = 0, reweighted = 0;
  double direct = 0;  // the part from light reaching the detector without reflection
  // A camera pixel's S1, S2, S3 (a FullImportance's readings), beside pol = S0.
  std::array<double, 3> more{};
  // Adds a polarized reading of light `l` with weight g: the intensity to pol, and with a
  // full importance S1..S3 to `more`. Returns what pol got.
  double add_reading(const Importance& imp, const Stokes& l, double g) {
    const double v = measure(imp, l) * g;
    pol += v;
    return v;
  }
  double add_reading(const FullImportance& imp, const Stokes& l, double g) {
    const std::array<double, 4> v = measure_all(imp, l);
    pol += v[0] * g;
    for (int i = 0; i < 3; ++i)
      more[i] += v[i + 1] * g;
    return v[0] * g;
  }
  // The breakdown by light (HistoryScores::by_light): where set, every contribution to pol
  // (scalar without polarized transport) also adds, times by_light_weight, to its light's
  // entry of this row.
  double* by_light = nullptr;
  double by_light_weight = 1;
  void credit(int light, double e) {
    if (by_light) by_light[light] += by_light_weight * e;
  }
};

// Adds what walks found for detector k to a history's scores.
inline void add_walk_score(const WalkScore& w, std::size_t k, HistoryScores& s) {
  s.pol[k] += w.pol;
  s.scalar[k] += w.scalar;
  s.reweighted[k] += w.reweighted;
  s.direct[k] += w.direct;
}

class BackwardWalker {
 public:
  BackwardWalker(const Scene& scene, const TransportOptions& options)
      : scene_(scene), options_(options), images_(needs_images(scene, options)) {}

  // Whether mirror-image connections can find anything: specular planes, and point-like
  // lights or chains to area lights (lights at infinity have no images: a sky lit only
  // by them draws nothing for images). Checked once, not at every vertex.
  bool uses_images() const { return images_; }
  static bool needs_images(const Scene& scene, const TransportOptions& options) {
    if (scene.mirrors.empty()) return false;
    for (const Light& l : scene.lights)
      if (l.point_like() || (l.has_area() && options.specular_chain_depth >= 1)) return true;
    return false;
  }

  // Follows the path from `s` to its end, adding what it finds; first_bounce: the vertices
  // it has had (a branch of a split walk).
  template <class I>
  void walk(WalkStateT<I> s, Rng& rng, WalkScore& score, PathCounters& counters,
            int first_bounce = 0) const;
  // How many surfaces of delta lobes only a pinhole's walk splits at (WalkStateT::
  // delta_splits): up to 2^kDeltaSplits branches.
  static constexpr int kDeltaSplits = 2;
  // A luminance detector: the radiance arriving at its position from its view direction
  // (the walk starts along it with importance 1, a delta direction: a light seen directly
  // counts whole and is its direct part).
  void look(const PointDetector& det, Rng& rng, WalkScore& score, PathCounters& counters) const;
  // A camera pixel's sample: the same from `origin` along unit `dir`, the arriving light's
  // whole Stokes vector read in `frame` (frame.dir = -dir): S0 in pol, S1..S3 in more.
  void look_pixel(const Vec3& origin, const Vec3& dir, const Frame& frame, Rng& rng,
                  WalkScore& score, PathCounters& counters) const;

  // Next-event estimation from point x (on `primitive`, normal n) whose importance for
  // light arriving along d_in is given by `response` (d_in -> the arriving importance
  // before the cosine, and the scalar twin). `pdf_of` gives the solid-angle density with
  // which the walk itself would sample the reversed direction, for the MIS weight. Point-like
  // lights are also connected through every planar specular facet by their mirror images
  // (one reflection), the only way to find that light from this side. reweight is the
  // reweighted model's importance as a multiple of the scalar one (0: none, Scene::reweighted).
  template <class I = Importance, class Response, class Pdf>
  void connect_to_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                        Pdf&& pdf_of, Rng& rng, WalkScore& score, double reweight,
                        PathCounters& counters) const;

  // The two parts of connect_to_light() on their own: a sampled point of a light (direct
  // light, when x is a detector), and the mirror-image connections (the complete estimator
  // needs those alone at the detector, where it does no next-event estimation of its own).
  // area_only: a point-like light drawn scores nothing (its part is computed exactly).
  template <class I = Importance, class Response, class Pdf>
  void connect_to_sampled_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                                Pdf&& pdf_of, Rng& rng, WalkScore& score, double reweight,
                                PathCounters& counters, bool area_only = false) const;
  // Next-event estimation to each point-like light for certain (Scene::point_like_lights),
  // one shadow ray each; the sampled strategy then runs with area_only. A walk does this at
  // its first kEveryPointLightVertices vertices where there are at most kEveryPointLight
  // such lights: the light tree's choice among them costs variance that one shadow ray per
  // light removes, and it pays where the path still carries most of its weight (measured
  // in docs/precision.md and docs/cameras.md).
  static constexpr std::size_t kEveryPointLight = 32;
  static constexpr int kEveryPointLightVertices = 2;
  template <class I = Importance, class Response>
  void connect_to_every_point_light(const Vec3& x, int primitive, const Vec3& n,
                                    Response&& response, WalkScore& score, double reweight,
                                    PathCounters& counters) const;
  // Mirror images: light reaching x through chains of 1 to specular_chain_depth planar
  // specular facets (point-like lights: 1 to point_chain_depth), each chain found by reflecting the
  // light's point through the facets' planes, every leg's visibility checked. The part of
  // the point-like lights draws no random number: at a fixed point (a detector) it is a
  // constant, computed once.
  //
  // reference >= 0 (a walk's vertex): each chain is traced (its shadow rays, its Mueller
  // matrices) with a chance min(1, u / (kChainShare reference)), weighted by its inverse,
  // where u bounds what the chain can add (its unblocked light through the facets'
  // reflectances, read by the vertex) and reference is what next-event estimation found at
  // the vertex; a reference of 0 traces every chain. Negative: every chain, no number drawn.
  enum class Images { all, point_lights, area_lights };
  template <class I = Importance, class Response>
  void connect_via_mirrors(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                           Rng& rng, WalkScore& score, double reweight, PathCounters& counters,
                           Images which = Images::all, double reference = -1) const;
  // A chain whose bound u is below this share of the vertex's next-event estimate is
  // traced with the chance u / (share reference): what that adds to the variance is at most
  // share x reference x (the chains' light), against the reference's square (docs/physics.md,
  // "Point-like lights and mirrors"). Measured in docs/cameras.md.
  static constexpr double kChainShare = 0.1;

  static constexpr int kMaxChain = 8;

 private:
  // Next-event estimation's connection to a light at infinity along lp.dir (a shadow ray
  // beyond the bounding sphere, through thin sheets), MIS against the walk's own direction.
  template <class I, class Response, class Pdf>
  void connect_to_infinite_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                                 Pdf&& pdf_of, const LightPoint& lp, WalkScore& score,
                                 double reweight, PathCounters& counters) const;
  // A walk that left the scene along s.dir: the lights at infinity it sees there, each by
  // MIS against next-event estimation's choice of it (full weight after a delta lobe).
  template <class I>
  void add_escape(const WalkStateT<I>& s, WalkScore& score, PathCounters& counters) const;
  // The state after the vertex `hit` where lobe sample smp was taken: the importance
  // through the lobe, and the vertex's kind (delta, a thin sheet, a planar mirror's chain).
  template <class I>
  void advance(WalkStateT<I>& s, const Hit& hit, const Material& m, const SurfaceFrame& sf,
               const BxdfSample& smp) const;
  // Next-event estimation's connection to the chosen point lp of a light (not at infinity):
  // a shadow ray, MIS against the walk's own direction for an area light.
  template <class I, class Response, class Pdf>
  void connect_to_light_point(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                              Pdf&& pdf_of, const LightPoint& lp, WalkScore& score, double reweight,
                              PathCounters& counters) const;

  // What a connection to light `light` adds: its Stokes vector (emitted along w with
  // `amount`, through the transmission t) read by the importance, times g, and the scalar
  // twin; credited to the light.
  template <class I>
  void add_connection(const I& imp, double imp_scalar, const SegmentTransmission& t, int light,
                      const Vec3& w, double amount, double g, double reweight,
                      WalkScore& score) const;
  struct ImageTarget {
    Vec3 point;
    int light = -1;
    double pdf_area = 0;  // area lights: the density of the sampled point
  };
  // What the walk's state s adds, seeing light `light` along -s.dir with `radiance` and
  // the MIS weight w (an area light hit, a luminous opening seen): credited to the light,
  // and direct light on the detector's first segment.
  template <class I>
  void add_seen_light(const WalkStateT<I>& s, int light, double radiance, double w,
                      WalkScore& score, PathCounters& counters) const;
  // A pinhole's walk: from `origin` along `dir` with `importance`, the direction a delta;
  // a camera's sees luminous openings.
  template <class I>
  void look_from(const Vec3& origin, const Vec3& dir, const I& importance, Rng& rng,
                 WalkScore& score, PathCounters& counters, bool sees_openings = false) const;
  template <class Visit>
  void for_each_chain(int k, int primitive, Visit&& visit) const;
  template <class I, class Response>
  void connect_chain(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                     const ImageTarget& target, const int* chain, int k, Rng& rng, double reference,
                     WalkScore& score, double reweight, PathCounters& counters) const;

  const Scene& scene_;
  TransportOptions options_;
  bool images_ = false;
};

// A detector's response to light arriving along d_in: it reads intensity, from the side
// its normal faces.
inline auto detector_response(const Vec3& normal) {
  return [normal](const Vec3& d_in, Importance& imp, double& scalar) {
    if (dot(d_in, normal) >= 0) return;  // from behind the detector
    imp = {{1, 0, 0, 0}, make_frame(d_in, normal)};
    scalar = 1;
  };
}

// The power heuristic weight of a strategy with density a against one with density b.
inline double mis_weight(double a, double b) {
  return a * a / (a * a + b * b);
}

template <class I, class Response, class Pdf>
void BackwardWalker::connect_to_light(const Vec3& x, int primitive, const Vec3& n,
                                      Response&& response, Pdf&& pdf_of, Rng& rng, WalkScore& score,
                                      double reweight, PathCounters& counters) const {
  connect_to_sampled_light<I>(x, primitive, n, response, pdf_of, rng, score, reweight, counters);
  if (images_) connect_via_mirrors<I>(x, primitive, n, response, rng, score, reweight, counters);
}

template <class I, class Response, class Pdf>
void BackwardWalker::connect_to_sampled_light(const Vec3& x, int primitive, const Vec3& n,
                                              Response&& response, Pdf&& pdf_of, Rng& rng,
                                              WalkScore& score, double reweight,
                                              PathCounters& counters, bool area_only) const {
  const auto [u1, u2] = draw2(rng);  // then the light's choice (draw2: sequenced)
  const double u_light = scene_.lights.size() > 1 ? rng.uniform() : 0.0;
  // Only point-like lights: nothing to choose (the numbers are drawn all the same, so the
  // stream does not depend on it).
  if (area_only && !(scene_.area_flux() > 0) && scene_.infinite_lights.empty()) return;
  LightPoint lp = scene_.sample_light_point(x, n, u_light, u1, u2);
  if (lp.light < 0 || (area_only && lp.delta)) return;
  const Light& light = scene_.lights[lp.light];
  if (lp.infinite) {
    if (scene_.portals.serve_from(light)) {  // a sky seen through windows
      const auto [u3, u4] = draw2(rng);
      scene_.aim_through_portals(lp, x, u1, u2, u3, u4);
    }
    connect_to_infinite_light<I>(x, primitive, n, response, pdf_of, lp, score, reweight, counters);
    return;
  }
  connect_to_light_point<I>(x, primitive, n, response, pdf_of, lp, score, reweight, counters);
}

template <class I, class Response>
void BackwardWalker::connect_to_every_point_light(const Vec3& x, int primitive, const Vec3& n,
                                                  Response&& response, WalkScore& score,
                                                  double reweight, PathCounters& counters) const {
  for (int li : scene_.point_like_lights) {
    LightPoint lp;
    lp.light = li;
    lp.point = scene_.lights[li].center;
    lp.delta = true;
    lp.pdf_area = 1;  // chosen for certain
    connect_to_light_point<I>(
        x, primitive, n, response, [](const Vec3&) { return 0.0; }, lp, score, reweight, counters);
  }
}

template <class I, class Response, class Pdf>
void BackwardWalker::connect_to_light_point(const Vec3& x, int primitive, const Vec3& n,
                                            Response&& response, Pdf&& pdf_of, const LightPoint& lp,
                                            WalkScore& score, double reweight,
                                            PathCounters& counters) const {
  const Light& light = scene_.lights[lp.light];
  Vec3 w = x - lp.point;  // the light's direction of travel
  const double d2 = length_squared(w);
  if (d2 == 0) return;
  w = w / std::sqrt(d2);
  // Point-like lights: intensity I(w) arrives as illuminance I / d^2 at normal incidence,
  // and only this strategy can find them (no MIS partner). Area lights: radiance, the
  // light's cosine, and MIS against the walk hitting the light itself.
  const double cos_light = lp.delta ? 1.0 : dot(w, light.normal);
  if (cos_light <= 0) return;
  const double emitted = lp.delta ? light.flux * light.emission_kernel(w) : light.radiance();
  if (emitted <= 0) return;
  I imp;
  double imp_scalar = 0;
  response(w, imp, imp_scalar);
  if (imp.first() == 0 && imp_scalar == 0) return;
  ++counters.shadow_rays;
  const SegmentTransmission t = scene_.transmission(x, lp.point, primitive, true);
  if (t.blocked) return;
  ++counters.contributions;
  const double cos_x = std::fabs(dot(w, n));
  const double mis = lp.delta ? 1.0 : mis_weight(lp.pdf_area * d2 / cos_light, pdf_of(w));
  const double g = cos_x * cos_light / d2 / lp.pdf_area * mis;
  add_connection(imp, imp_scalar, t, lp.light, w, emitted, g, reweight, score);
}

template <class I>
void BackwardWalker::add_connection(const I& imp, double imp_scalar, const SegmentTransmission& t,
                                    int light, const Vec3& w, double amount, double g,
                                    double reweight, WalkScore& score) const {
  const double pol =
      options_.polarized
          ? score.add_reading(imp, t.apply(scene_.lights[light].emitted(w, amount)), g)
          : 0;
  const double scalar = imp_scalar * amount * g * t.scalar;
  score.scalar += scalar;
  score.reweighted += scalar * reweight;
  score.credit(light, options_.polarized ? pol : scalar);
}

template <class I, class Response, class Pdf>
void BackwardWalker::connect_to_infinite_light(const Vec3& x, int primitive, const Vec3& n,
                                               Response&& response, Pdf&& pdf_of,
                                               const LightPoint& lp, WalkScore& score,
                                               double reweight, PathCounters& counters) const {
  const Light& light = scene_.lights[lp.light];
  const double radiance = light.radiance_from(lp.dir);
  if (!(radiance > 0) || !(lp.pdf_dir > 0)) return;
  const Vec3 w = -lp.dir;  // the light's direction of travel
  I imp;
  double imp_scalar = 0;
  response(w, imp, imp_scalar);
  if (imp.first() == 0 && imp_scalar == 0) return;
  ++counters.shadow_rays;
  const SegmentTransmission t =
      scene_.transmission(x, scene_.far_point(x, lp.dir), primitive, true);
  if (t.blocked) return;
  ++counters.contributions;
  // Radiance times the cosine at x over the direction's density (solid angle, the choice
  // of the light included).
  const double g = std::fabs(dot(w, n)) / lp.pdf_dir * mis_weight(lp.pdf_dir, pdf_of(w));
  add_connection(imp, imp_scalar, t, lp.light, w, radiance, g, reweight, score);
}

template <class I>
void BackwardWalker::add_escape(const WalkStateT<I>& s, WalkScore& score,
                                PathCounters& counters) const {
  // Next-event estimation would have aimed from the last vertex that was not a thin sheet
  // (the portals' density depends on it).
  const Vec3 vertex = s.origin - s.travelled * s.dir;
  for (int j : scene_.infinite_lights) {
    const Light& light = scene_.lights[j];
    const double radiance = light.radiance_from(s.dir);
    if (!(radiance > 0)) continue;
    const double w = s.delta ? 1.0 : mis_weight(s.pdf, scene_.infinite_pdf(j, vertex, s.dir));
    const double pol =
        options_.polarized ? score.add_reading(s.pol, light.emitted(-s.dir, radiance), w) : 0;
    const double scalar = options_.scalar ? s.scalar * radiance * w : 0;
    score.scalar += scalar;
    score.reweighted += scalar * s.reweight;
    score.credit(j, options_.polarized ? pol : scalar);
    ++counters.contributions;
    if (s.from_detector) score.direct += options_.polarized ? pol : scalar;
  }
}

template <class I, class Response>
void BackwardWalker::connect_via_mirrors(const Vec3& x, int primitive, const Vec3& n,
                                         Response&& response, Rng& rng, WalkScore& score,
                                         double reweight, PathCounters& counters, Images which,
                                         double reference) const {
  if (scene_.mirrors.empty()) return;
  const int depth = options_.specular_chain_depth;
  ImageTarget target;
  // One reflection: only the planes whose normals can be the half vector between the
  // directions to x and to the light's point (the tree; every plane when there is none).
  const auto one_reflection = [&](const ImageTarget& t, int fixed) {
    auto one = [&](const int* chain) {
      connect_chain<I>(x, primitive, n, response, t, chain, 1, rng, reference, score, reweight,
                       counters);
    };
    if (scene_.mirror_tree.empty()) {
      for_each_chain(1, primitive, one);
    } else {
      counters.mirror_nodes += scene_.mirror_tree.for_each_candidate(
          x, t.point,
          [&](int plane) {
            const MirrorPlane& f = scene_.mirrors[plane];
            if (f.primitive < 0 || f.primitive != primitive) one(&plane);
          },
          fixed);
    }
  };
  // Point-like lights, each of them: no path can hit one, so images are their only route
  // through specular facets, always at least one deep.
  for (std::size_t li = 0; li < scene_.lights.size() && which != Images::area_lights; ++li) {
    const Light& light = scene_.lights[li];
    if (!light.point_like()) continue;
    target = {light.center, static_cast<int>(li), 0};
    one_reflection(target,
                   li < scene_.mirror_point_slot.size() ? scene_.mirror_point_slot[li] : -1);
    for (int k = 2; k <= options_.point_chain_depth; ++k)
      for_each_chain(k, primitive, [&](const int* chain) {
        connect_chain<I>(x, primitive, n, response, target, chain, k, rng, reference, score,
                         reweight, counters);
      });
  }
  // Area lights: one sampled point for every chain, which then owns those paths (the walks
  // skip them: WalkState::chain).
  if (depth >= 1 && scene_.area_flux() > 0 && which != Images::point_lights) {
    const auto [u_light, u1, u2] = draw3(rng);
    const LightPoint lp = scene_.sample_area_light_point(u_light, u1, u2);
    target = {lp.point, lp.light, lp.pdf_area};
    one_reflection(target, -1);
    for (int k = 2; k <= depth; ++k)
      for_each_chain(k, primitive, [&](const int* chain) {
        connect_chain<I>(x, primitive, n, response, target, chain, k, rng, reference, score,
                         reweight, counters);
      });
  }
}

template <class Visit>
void BackwardWalker::for_each_chain(int k, int primitive, Visit&& visit) const {
  // Facet sequences f_1 ... f_k (f_1 nearest the vertex), no facet twice in a row.
  const int count = static_cast<int>(scene_.mirrors.size());
  int chain[kMaxChain] = {};
  int level = 0;
  chain[0] = -1;
  while (level >= 0) {
    if (++chain[level] >= count) {
      --level;
      continue;
    }
    const MirrorPlane& f = scene_.mirrors[chain[level]];
    if (level == 0 ? f.primitive >= 0 && f.primitive == primitive
                   : chain[level] == chain[level - 1])
      continue;
    if (level + 1 == k) {
      visit(chain);
    } else {
      ++level;
      chain[level] = -1;
    }
  }
}

template <class I, class Response>
void BackwardWalker::connect_chain(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                                   const ImageTarget& target, const int* chain, int k, Rng& rng,
                                   double reference, WalkScore& score, double reweight,
                                   PathCounters& counters) const {
  const Light& light = scene_.lights[target.light];
  // The light's images through f_k, ..., f_1; the unfolded path runs straight from x to the
  // last one, meeting each facet within its bounds on the way.
  Vec3 image[kMaxChain + 1];
  image[k] = target.point;
  for (int j = k; j >= 1; --j) {
    const MirrorPlane& f = scene_.mirrors[chain[j - 1]];
    image[j - 1] = image[j] - 2 * dot(image[j] - f.point, f.normal) * f.normal;
  }
  Vec3 at[kMaxChain + 2];  // x, the reflection points, the light
  int hit[kMaxChain + 1];  // the primitive of each reflection point
  at[0] = x;
  hit[0] = primitive;
  for (int j = 1; j <= k; ++j) {
    const MirrorPlane& f = scene_.mirrors[chain[j - 1]];
    const double side = dot(at[j - 1] - f.point, f.normal);
    // On the plane itself (a vertex of it, to the grouping's 1e-7) there is no reflection;
    // the back of a closed shape absorbs.
    if (std::fabs(side) < 1e-6 || (f.front_only && side < 0)) return;
    const Vec3 to = image[j - 1] - at[j - 1];
    const double d = length(to);
    const Ray ray{at[j - 1], to / d};
    const double t = scene_.mirror_distance(f, ray, d, hit[j]);
    if (t == kInfinity) return;
    at[j] = ray.origin + t * ray.dir;
  }
  at[k + 1] = target.point;
  const double D = length(image[0] - x);                 // the unfolded length of the path
  const Vec3 w_light = normalize(at[k] - target.point);  // leaving the light
  const Vec3 w_x = normalize(x - at[1]);                 // arriving at x
  double amount, g = std::fabs(dot(w_x, n)) / (D * D);
  if (light.has_area()) {
    const double cos_light = dot(w_light, light.normal);
    if (cos_light <= 0) return;
    amount = light.radiance();
    g *= cos_light / target.pdf_area;
  } else {
    amount = light.flux * light.emission_kernel(w_light);
  }
  if (amount <= 0) return;
  I imp;
  double imp_scalar = 0;
  response(w_x, imp, imp_scalar);
  if (imp.first() == 0 && imp_scalar == 0) return;
  // Each facet's reflection by its delta lobes, from the light along the chain; leaving[j]:
  // the light's direction from reflection point j + 1 towards point j (x at j = 0).
  LobeValue lobe[kMaxChain];
  Vec3 leaving[kMaxChain];
  double reflected = 1;
  for (int j = k; j >= 1; --j) {
    const MirrorPlane& f = scene_.mirrors[chain[j - 1]];
    leaving[j - 1] = normalize(at[j - 1] - at[j]);
    lobe[j - 1] = scene_.materials[f.material].delta_reflection(SurfaceFrame::from_normal(f.normal),
                                                                j == k ? w_light : leaving[j]);
    reflected *= lobe[j - 1].scalar;
  }
  if (reference >= 0) {
    // The chain's roulette (connect_via_mirrors): u, what it would add unblocked.
    const double u = std::max(imp.first(), imp_scalar) * amount * g * reflected;
    const double bar = kChainShare * reference;
    if (u < bar) {
      const double chance = u / bar;
      if (!(rng.uniform() < chance)) return;
      g /= chance;
    }
  }
  // Each leg passes thin sheets with their matrices.
  counters.shadow_rays += k + 1;
  const SegmentTransmission first = scene_.transmission(at[k], target.point, hit[k], true);
  if (first.blocked) return;
  Stokes light_stokes = first.apply(light.emitted(w_light, amount));
  double scalar = first.scalar, factor = 1;
  for (int j = k; j >= 1; --j) {
    const MirrorPlane& f = scene_.mirrors[chain[j - 1]];
    const SegmentTransmission leg = scene_.transmission(at[j - 1], at[j], hit[j - 1], true);
    if (leg.blocked) return;
    const SurfaceFrame sf = SurfaceFrame::from_normal(f.normal);
    if (options_.polarized)
      light_stokes = leg.apply(interact(light_stokes, sf, leaving[j - 1], lobe[j - 1].m));
    scalar *= lobe[j - 1].scalar * leg.scalar;
    if (reweight > 0)
      factor *= scene_.reweighted.factor_reflection(f.material,
                                                    dot(j == k ? w_light : leaving[j], f.normal));
  }
  ++counters.contributions;
  const double pol = options_.polarized ? score.add_reading(imp, light_stokes, g) : 0;
  const double sc = options_.scalar ? imp_scalar * scalar * amount * g : 0;
  score.scalar += sc;
  score.reweighted += sc * reweight * factor;
  score.credit(target.light, options_.polarized ? pol : sc);
}

}  // namespace stokeslux
