#pragma once
// The scene the transport layer sees: materials, primitives (surfaces and the bodies of
// lights), triangle meshes, lights and detectors, all resolved to indices, plus ray
// queries. Analytic primitives are searched linearly and exactly (rooms have a few dozen);
// triangles go through Embree (scene/mesh_accelerator.h).

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "optics/material.h"
#include "scene/camera.h"
#include "scene/detectors.h"
#include "scene/light_tree.h"
#include "scene/lights.h"
#include "scene/mesh.h"
#include "scene/mesh_accelerator.h"
#include "scene/mirror_plane.h"
#include "scene/mirror_tree.h"
#include "scene/portals.h"
#include "scene/reweighted_model.h"
#include "scene/segment_transmission.h"
#include "scene/shapes.h"

namespace stokeslux {

// A point on a light chosen for next-event estimation.
struct LightPoint {
  Vec3 point;
  int light = -1;
  double pdf_area = 0;  // per square metre, including the choice of the light; for a
                        // point-like light (delta) the probability of choosing it
  bool delta = false;   // a point-like light: no area, nothing to hit
  // A light at infinity: `dir` is the unit direction towards it and pdf_dir its density
  // per steradian (the choice included); `point` is unset (Scene::far_point).
  bool infinite = false;
  Vec3 dir;
  double pdf_dir = 0;
};

// An axis-aligned box whose six faces are the primitives first to first + 5. No segment
// between two points of a closed convex body crosses its surface, so a shadow ray with
// both ends in the box (a room and what lies in it) skips the six faces.
// Points on the faces count as held: the bounds are widened once, by 1e-7 of the box's size.
struct BoxFaces {
  Vec3 lo, hi;  // widened
  int first = 0;
  BoxFaces(const Vec3& box_lo, const Vec3& box_hi, int first_face) : first(first_face) {
    const Vec3 size = box_hi - box_lo;
    const double eps = 1e-7 * (1 + std::max({size.x, size.y, size.z}));
    lo = box_lo - Vec3{eps, eps, eps};
    hi = box_hi + Vec3{eps, eps, eps};
  }
  bool holds(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

struct Scene {
  std::vector<Material> materials;
  // A second scalar model scored on the same paths (simulation.compare_mirror), off unless
  // the run compares models.
  ReweightedModel reweighted;
  std::vector<std::string> material_names;
  std::vector<Primitive> primitives;
  std::vector<BoxFaces> boxes;  // in increasing order of `first`
  std::vector<TriangleMesh> meshes;
  std::shared_ptr<const MeshAccelerator> accelerator;  // built by build() when there are meshes
  std::vector<MirrorPlane> mirrors;                    // planar specular surfaces, built by build()
  MirrorTree mirror_tree;  // over `mirrors`, for one-reflection point-light images
  // Per light, its point's index in the tree's prepared points (-1: area light, or none).
  std::vector<int> mirror_point_slot;
  bool has_sheets = false;  // some material has a null (direction-preserving) lobe
  // A sphere holding every surface, light body and detector (build()): lights at infinity
  // start their histories on its disc, and their shadow rays end beyond it.
  Vec3 bound_center;
  double bound_radius = 1;
  // prepare_light_selection(): running sums of the fluxes in the lights' order, and the
  // area lights' with their indices. Empty (or of another size: lights added since) means
  // the sums are taken light by light.
  std::vector<double> light_sums, area_light_sums;
  std::vector<int> area_light_index;
  // Next-event estimation's choice among the lights with a position, by their importance
  // at the vertex (scene/light_tree.h), where there are two or more of them; the lights at
  // infinity keep their share of the flux. Made by prepare_light_selection().
  LightTree light_tree;
  double infinite_flux = 0;  // the lights at infinity's
  double placed_share() const { return 1 - infinite_flux / total_flux(); }
  bool tree_selects() const { return light_tree.size() >= 2 && light_sums.size() == lights.size(); }
  std::vector<int> infinite_lights;  // the indices of the lights at infinity (build())
  // The point-like lights with a luminous opening, which cameras see (build();
  // scene/luminous_openings.h).
  std::vector<int> opening_lights;
  std::vector<int> point_like_lights;  // (build())
  // The box of every surface, detector and point-like light, barely widened, and per
  // primitive whether its plane has the whole box on one side (a convex room's walls,
  // however split): no segment with both ends in the box can cross it, and occluded()
  // skips it there. Made by build(); of another size than `primitives`: not used.
  Vec3 scene_lo, scene_hi;
  std::vector<char> bounds_scene;
  bool all_bound_scene = false;  // every primitive does (an empty convex room)
  void prepare_scene_bounds();
  // Windows as portals for the lights at infinity (scene/portals.h): the openings the scene
  // declares (no surface), and the portals build() chooses among them and the thin sheets.
  std::vector<Portal> openings;
  PortalSet portals;

  // Distance along `ray` to mirror plane f within (0, t_max) where the plane's surface is
  // (inside its rect or disc, or in one of its triangles), kInfinity if none; `primitive`
  // receives what was hit (as in Hit::primitive).
  double mirror_distance(const MirrorPlane& f, const Ray& ray, double t_max, int& primitive) const;

  // Prepares the ray queries: call once the geometry is complete.
  void build();
  // The bounding sphere and the lights at infinity's fluxes across its disc (in build()).
  void bound_lights_at_infinity();
  std::vector<Light> lights;
  std::vector<PointDetector> detectors;  // grid points included
  std::vector<DetectorGrid> grids;
  std::vector<GlareObserver> observers;
  std::vector<Camera> cameras;

  double total_flux() const;
  // Picks a light with probability proportional to its flux; u uniform in [0, 1). A binary
  // search of the fluxes' running sums (build()): a hall of 1,000 luminaires picks in ten
  // steps, not a thousand.
  int pick_light(double u) const;

  // Next-event estimation's light for a vertex at x with normal n: one chosen in
  // proportion to flux, or with the tree (tree_selects()) a light at infinity by its flux
  // and one with a position by its importance at x; then a uniform point on it. light = -1:
  // no light can reach x.
  LightPoint sample_light_point(const Vec3& x, const Vec3& n, double u_light, double u1,
                                double u2) const;
  // The area density sample_light_point() has at a point of light `i` from x, n.
  double light_pdf_area(int i, const Vec3& x, const Vec3& n) const {
    return light_choice(i, x, n) / lights[i].area();
  }
  // The probability that sample_light_point() chooses light i from x, n; light_choice(i)
  // that of a light at infinity (or of any light where the flux alone chooses).
  double light_choice(int i) const { return lights[i].flux / total_flux(); }
  double light_choice(int i, const Vec3& x, const Vec3& n) const;
  // Light i at infinity: the density per steradian with which sample_light_point() picks
  // it and then direction w (towards it).
  // With portals (a sky), the density depends on the point x the direction leaves.
  double infinite_pdf(int i, const Vec3& x, const Vec3& w) const {
    const Light& l = lights[i];
    return light_choice(i) * (portals.serve_from(l) ? portals.pdf(l, x, w) : l.pdf_incoming(w));
  }
  // Next-event estimation of a light at infinity from x where the portals serve it
  // (portals.serve_from): lp (from sample_light_point(), with u1, u2) aimed through them
  // or kept, by u3 and u4 (scene/portals.h), with its mixture density.
  void aim_through_portals(LightPoint& lp, const Vec3& x, double u1, double u2, double u3,
                           double u4) const;
  // A point far along unit direction w from x, beyond every surface (a shadow ray's end).
  Vec3 far_point(const Vec3& x, const Vec3& w) const {
    return x + (2 * bound_radius + length(x - bound_center) + 1) * w;
  }
  // Where a history from a light at infinity starts, travelling along unit d: a uniform
  // point of the bounding sphere's disc facing the light (area pi R^2), outside the sphere.
  Vec3 infinite_emission_point(const Vec3& d, double u1, double u2) const;
  // The same with portals (scene/portals.h): u3 chooses a line through a portal or the
  // disc's; `weight` receives the factor on the history's flux (the disc's density over
  // the mixture's), 1 without portals.
  Vec3 infinite_start(const Vec3& d, double u1, double u2, double u3, double u4,
                      double& weight) const;
  // Chooses the portals among the openings and the thin sheets (in build()).
  void prepare_portals();
  // The flux of the area lights alone, and a point on one of them chosen in proportion to
  // it (pdf_area per square metre, the choice included): the mirror-image connections'
  // own light sampling.
  double area_flux() const;
  LightPoint sample_area_light_point(double u_light, double u1, double u2) const;
  // The running sums of the lights' fluxes (all, and the area lights'), made by build()
  // once every flux is known; what picks a light in proportion to its flux.
  void prepare_light_selection();

  // Nearest hit along the ray beyond t_min, skipping primitive `skip` (the planar
  // primitive or triangle the ray leaves, which it cannot hit again; -1 for none).
  Hit intersect(const Ray& ray, int skip, double t_min = 1e-9) const;
  // True if anything blocks the open segment from `from` (on primitive `skip`) to `to`.
  // Stops at the first blocker. Thin sheets block here too: see transmission().
  bool occluded(const Vec3& from, const Vec3& to, int skip) const {
    // An empty convex room (every primitive bounds it, no triangles) with both ends in its
    // box: nothing to test. Inline: the local estimate asks this for every detector at
    // every collision.
    if (empty_convex_room() && in_scene_box(from) && in_scene_box(to)) return false;
    return occluded_in_general(from, to, skip);
  }
  // Every primitive's plane bounds the scene's box and there are no triangles: no segment
  // with both ends in the box can be blocked (prepare_scene_bounds()).
  bool empty_convex_room() const {
    return all_bound_scene && !accelerator && bounds_scene.size() == primitives.size();
  }
  bool occluded_in_general(const Vec3& from, const Vec3& to, int skip) const;
  bool in_scene_box(const Vec3& p) const {
    return p.x >= scene_lo.x && p.x <= scene_hi.x && p.y >= scene_lo.y && p.y <= scene_hi.y &&
           p.z >= scene_lo.z && p.z <= scene_hi.z;
  }
  // The shadow query: the segment from `from` (on primitive `skip`) to `to`, passing every
  // thin sheet with its Mueller matrix (Radiance passes its glass the same way) and blocked
  // by anything else. The light travels from `to` to `from` when light_towards_from, else
  // from `from` to `to`; the matrices are those for that direction.
  SegmentTransmission transmission(const Vec3& from, const Vec3& to, int skip,
                                   bool light_towards_from) const {
    if (!has_sheets) {
      // The common case: a yes-or-no query that stops at the first blocker.
      SegmentTransmission out;
      out.blocked = occluded(from, to, skip);
      return out;
    }
    return transmission_through_sheets(from, to, skip, light_towards_from);
  }
  SegmentTransmission transmission_through_sheets(const Vec3& from, const Vec3& to, int skip,
                                                  bool light_towards_from) const;
  // Whether primitive `p` (as in Hit::primitive) is flat: analytic rects and discs, triangles.
  bool planar(int p) const {
    return p >= static_cast<int>(primitives.size()) || primitives[p].planar();
  }
  // The surface a path hits absorbs (ends the path) there: material-less bodies, and the
  // back of closed shapes whose material does not transmit.
  bool absorbs(const Hit& h) const {
    return h.material < 0 || (!h.front && !h.two_sided && !materials[h.material].transmits());
  }
};

// For each detector, the index of the grid it is a point of, -1 for a detector of its own
// (outputs summarize grids by their metrics).
std::vector<int> grid_of_detectors(const Scene& scene);

// The breakdown of E by light (HistoryScores::by_light): a row for every detector that is
// not a grid point, per detector its row or -1; empty (no breakdown) with one light, or
// where rows x lights would exceed kMaxLightBreakdown entries.
constexpr std::size_t kMaxLightBreakdown = 1 << 16;
std::vector<int> light_breakdown_rows(const Scene& scene);

// Whether a maintenance factor mf < 1 changes anything: it applies to the electric lights
// (every light but the sky and the sun), whose maintained flux the run then uses; daylight
// is not maintained.
bool maintenance_applies(const Scene& scene, double mf);
// Whether the scene has daylight (a sky or the sun) as well.
bool has_daylight(const Scene& scene);

// The daylight factor's denominator: with one sky as the scene's only light, its
// unobstructed horizontal illuminance (lx); 0 for any other lighting.
double daylight_reference(const Scene& scene);

// The smallest axis-aligned box holding every surface (lights' bodies left out); false if
// the scene has none.
bool surface_bounds(const Scene& scene, Vec3& lo, Vec3& hi);

// Adds an axis-aligned box of six one-sided rectangles whose normals face into (inward) or
// out of it, with its BoxFaces (the shadow rays' shortcut).
void add_box(Scene& scene, const Vec3& lo, const Vec3& hi, int material, bool inward);

}  // namespace stokeslux
