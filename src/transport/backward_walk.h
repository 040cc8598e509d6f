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
};

struct WalkScore {
  double pol = 0, scalar = 0;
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
  // which the walk itself would sample the reversed direction, for the MIS weight.
  template <class Response, class Pdf>
  void connect_to_light(const Vec3& x, int primitive, const Vec3& n, Response&& response,
                        Pdf&& pdf_of, Rng& rng, double& pol, double& scalar,
                        PathCounters& counters) const;

 private:
  const Scene& scene_;
  TransportOptions options_;
};

// The power heuristic weight of a strategy with density a against one with density b.
inline double mis_weight(double a, double b) {
  return a * a / (a * a + b * b);
}

template <class Response, class Pdf>
void BackwardWalker::connect_to_light(const Vec3& x, int primitive, const Vec3& n,
                                      Response&& response, Pdf&& pdf_of, Rng& rng, double& pol,
                                      double& scalar, PathCounters& counters) const {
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
  if (scene_.occluded(x, lp.point, primitive)) return;
  ++counters.contributions;
  const double cos_x = std::fabs(dot(w, n));
  const double mis = lp.delta ? 1.0 : mis_weight(lp.pdf_area * d2 / cos_light, pdf_of(w));
  const double g = cos_x * cos_light / d2 / lp.pdf_area * mis;
  pol += measure(imp, light.emitted(w, emitted)) * g;
  scalar += imp_scalar * emitted * g;
}

}  // namespace stokeslux
