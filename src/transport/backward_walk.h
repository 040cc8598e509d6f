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
#include "scene/results.h"
#include "scene/scene.h"

namespace stokeslux {

// The open end of a backward path: the walk leaves `origin` along `dir`.
struct WalkState {
  Vec3 origin;
  int primitive = -1;  // the primitive origin lies on (-1: a detector in the open)
  Vec3 dir;            // tracing direction; the light travels along -dir
  Importance pol;      // pol.frame.dir == -dir
  double scalar = 0;
  double pdf = 0;              // solid-angle density dir was sampled with; unused after a delta
  bool delta = false;          // dir came from a delta lobe (no MIS partner)
  bool from_detector = false;  // the first segment: what it finds is direct light
  double travelled = 0;        // distance since the last vertex that was not a thin sheet
                               // (the light's density for MIS is measured from there)
  double mirror_ratio = 0;     // the mirror model's importance / the scalar one (0: off)
};

struct WalkScore {
  double pol = 0, scalar = 0, mirror = 0;
  double direct = 0;  // the part from light reaching the detector without reflection
};

class BackwardWalker {
 public:
  BackwardWalker(const Scene& scene, const TransportOptions& options)
      : scene_(scene), options_(options) {}

  // Follows the path from `s` to its end, adding what it finds.
  void walk(WalkState s, Rng& rng, WalkScore& score, PathCounters& counters) const;

  // Next-event estimation from point x (on `primitive`, normal n) whose importance for
  // light arriving along d_in is given by `response` (d_in -> the arriving importance
  // before the cosine, and the scalar twin). `pdf_of` gives the solid-angle density with
  // which the walk itself would sample the reversed direction, for the MIS weight. Point-like
  // lights are also connected through every planar specular facet by their mirror images
  // (one reflection), the only way to find that light from this side. mirror_ratio is the
  // mirror model's importance as a multiple of the scalar one (0: no mirror model).
  template <class Response, class Pdf>
  void connect_to_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                        Pdf&& pdf_of, Rng& rng, WalkScore& score, double mirror_ratio,
                        PathCounters& counters) const;

  // The two parts of connect_to_light() on their own: a sampled point of a light (direct
  // light, when x is a detector), and the mirror-image connections (the complete estimator
  // needs those alone at the detector, where it does no next-event estimation of its own).
  template <class Response, class Pdf>
  void connect_to_sampled_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                                Pdf&& pdf_of, Rng& rng, WalkScore& score, double mirror_ratio,
                                PathCounters& counters) const;
  template <class Response>
  void connect_via_mirrors(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                           WalkScore& score, double mirror_ratio, PathCounters& counters) const;

 private:
  const Scene& scene_;
  TransportOptions options_;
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

template <class Response, class Pdf>
void BackwardWalker::connect_to_light(const Vec3& x, int primitive, const Vec3& n,
                                      Response&& response, Pdf&& pdf_of, Rng& rng, WalkScore& score,
                                      double mirror_ratio, PathCounters& counters) const {
  connect_to_sampled_light(x, primitive, n, response, pdf_of, rng, score, mirror_ratio, counters);
  if (!scene_.mirrors.empty())
    connect_via_mirrors(x, primitive, n, response, score, mirror_ratio, counters);
}

template <class Response, class Pdf>
void BackwardWalker::connect_to_sampled_light(const Vec3& x, int primitive, const Vec3& n,
                                              Response&& response, Pdf&& pdf_of, Rng& rng,
                                              WalkScore& score, double mirror_ratio,
                                              PathCounters& counters) const {
  const LightPoint lp = scene_.sample_light_point(scene_.lights.size() > 1 ? rng.uniform() : 0.0,
                                                  rng.uniform(), rng.uniform());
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
  Importance imp;
  double imp_scalar = 0;
  response(w, imp, imp_scalar);
  if (imp.row[0] == 0 && imp_scalar == 0) return;
  ++counters.shadow_rays;
  const SegmentTransmission t = scene_.transmission(x, lp.point, primitive, true);
  if (t.blocked) return;
  ++counters.contributions;
  const double cos_x = std::fabs(dot(w, n));
  const double mis = lp.delta ? 1.0 : mis_weight(lp.pdf_area * d2 / cos_light, pdf_of(w));
  const double g = cos_x * cos_light / d2 / lp.pdf_area * mis;
  score.pol += measure(imp, t.apply(light.emitted(w, emitted))) * g;
  score.scalar += imp_scalar * emitted * g * t.scalar;
  score.mirror += imp_scalar * emitted * g * t.scalar * mirror_ratio;
}

template <class Response>
void BackwardWalker::connect_via_mirrors(const Vec3& x, int primitive, const Vec3& n,
                                         Response&& response, WalkScore& score, double mirror_ratio,
                                         PathCounters& counters) const {
  for (std::size_t li = 0; li < scene_.lights.size(); ++li) {
    const Light& light = scene_.lights[li];
    if (light.has_area()) continue;
    const Vec3& L = light.center;
    for (const MirrorFacet& f : scene_.mirrors) {
      if (f.primitive == primitive) continue;
      const double side_x = dot(x - f.point, f.normal), side_l = dot(L - f.point, f.normal);
      if (side_x * side_l <= 0) continue;        // a reflection needs both on the same side
      if (f.front_only && side_x < 0) continue;  // the back of a closed shape absorbs
      const Vec3 image = L - 2 * side_l * f.normal;
      const Vec3 to_image = image - x;
      const double D = length(to_image);
      const Ray ray{x, to_image / D};
      const double t = scene_.mirror_distance(f, ray, D);
      if (t == kInfinity) continue;
      const Vec3 m = x + t * ray.dir;
      const Vec3 w1 = -ray.dir;               // the reflected light's direction, towards x
      const Vec3 w0 = reflect(w1, f.normal);  // the light's direction before the mirror
      const double intensity = light.flux * light.emission_kernel(w0);
      if (intensity <= 0) continue;
      Importance imp;
      double imp_scalar = 0;
      response(w1, imp, imp_scalar);
      if (imp.row[0] == 0 && imp_scalar == 0) continue;
      counters.shadow_rays += 2;
      // Light runs L -> m -> x; each leg passes thin sheets with their matrices.
      const SegmentTransmission to_x = scene_.transmission(x, m, primitive, true);
      if (to_x.blocked) continue;
      const SegmentTransmission to_m = scene_.transmission(m, L, f.primitive, true);
      if (to_m.blocked) continue;
      ++counters.contributions;
      const SurfaceFrame sf = SurfaceFrame::from_normal(f.normal);
      const LobeValue lobe = scene_.materials[f.material].delta_reflection(sf, w0);
      const double g = std::fabs(dot(w1, n)) / (D * D);
      if (options_.polarized) {
        const Stokes at_mirror = to_m.apply(light.emitted(w0, intensity));
        score.pol += measure(imp, to_x.apply(interact(at_mirror, sf, w1, lobe.m))) * g;
      }
      if (options_.scalar) {
        const double sc = imp_scalar * lobe.scalar * to_m.scalar * to_x.scalar * intensity * g;
        score.scalar += sc;
        if (mirror_ratio > 0)
          score.mirror +=
              sc * mirror_ratio * scene_.mirror_factor_reflection(f.material, dot(w0, f.normal));
      }
    }
  }
}

}  // namespace stokeslux
