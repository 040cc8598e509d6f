#pragma once
// Analytic primitives and their exact ray intersection: rectangles (a box is six of them),
// discs and spheres. A primitive has a front side (its normal); closed shapes (box,
// sphere) reflect only on the front and absorb on the back unless their material
// transmits (a glass block), open ones (rect, disc) scatter on both sides. The front is
// the outside of a transmitting material's medium (optics/dielectric_lobe.h).

#include "scene/ray.h"

namespace stokeslux {

enum class ShapeKind { rect, disc, sphere };

struct Primitive {
  ShapeKind kind = ShapeKind::rect;
  Vec3 center;
  Vec3 normal;                    // unit front normal (rect, disc)
  Vec3 u_axis, v_axis;            // unit in-plane axes, u_axis x v_axis = normal (disc: any)
  double half_u = 0, half_v = 0;  // rect half extents
  double radius = 0;              // disc, sphere
  bool inward = false;            // sphere: the front side is the inside
  bool two_sided = true;
  int material = -1;  // index into Scene::materials; -1 absorbs everything (black)
  int light = -1;     // index into Scene::lights when this primitive is an emitter's body
  // As a portal for the lights at infinity (scene/portals.h): -1 if it is a thin sheet,
  // 0 never, 1 always (the scene file's `portal`).
  signed char portal = -1;

  bool planar() const { return kind != ShapeKind::sphere; }
};

Primitive make_rect(const Vec3& center, const Vec3& u, const Vec3& v, int material, bool two_sided);
Primitive make_disc(const Vec3& center, const Vec3& normal, double radius, int material);
Primitive make_sphere(const Vec3& center, double radius, bool inward, int material);

// The distance to the nearest intersection with t in (t_min, t_max), kInfinity if none.
double hit_distance(const Primitive& p, const Ray& ray, double t_min, double t_max);

// Nearest intersection with t in (t_min, t_max); updates `hit` and returns true if closer
// than hit.t.
bool intersect(const Primitive& p, const Ray& ray, double t_min, double t_max, Hit& hit);

}  // namespace stokeslux
