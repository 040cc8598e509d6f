#pragma once
// Windows as portals (docs/daylight.md, "Windows as portals"): the openings and thin panes through
// which the sky and the sun reach the inside of a room. Seen from inside a closed room,
// a light at infinity shows only through them, so
//   - next-event estimation of a sky from a point x aims at a uniform point of a portal
//     (chosen by its apparent size from x) instead of drawing a direction from the whole
//     sky, and
//   - a forward history from a sky or the sun starts on a line through a portal (chosen
//     by its area projected along the light's direction) instead of a line through any
//     point of the scene's bounding disc.
// Both are mixtures with the portal-blind technique: kPortalFraction of the samples go
// through the portals, the rest as without them, and every sample is weighted by the sum
// of both densities (the balance heuristic of a one-sample mixture; Veach 1997, 9.2.4).
// That keeps the estimate unbiased whatever the portals are: a portal that lets no light
// in, light that enters another way (a gap no portal covers, a glass that is not a sheet),
// a detector outside the room; only the variance depends on the choice.
//
// A portal is a rectangle, a disc or a triangle: the scene's thin sheets (materials with a
// direction-preserving lobe: thin panes, polarizing and retarding films) in rect, disc
// and mesh surfaces when the scene has a light at infinity, and the openings a scene
// declares (a rect or disc with `portal: true` and no material: no surface, a hole).
// `portal: false` on a surface leaves it out. At most kMaxPortals, the largest.

#include <vector>

#include "core/vec3.h"
#include "scene/shapes.h"

namespace stokeslux {

struct Light;

// The share of the samples that go through the portals (the rest: as without them).
constexpr double kPortalFraction = 0.9;
// The most portals a scene uses: every sample through them tests each one.
constexpr std::size_t kMaxPortals = 64;

struct Portal {
  enum class Shape { rect, disc, triangle };
  Shape shape = Shape::rect;
  Vec3 center;          // rect, disc; a triangle's centroid
  Vec3 normal;          // unit
  Vec3 u_axis, v_axis;  // rect and disc: unit, in the plane; triangle: the edges b - a, c - a
  double half_u = 0, half_v = 0, radius = 0;
  Vec3 corner;  // a triangle's first vertex
  double area = 0;

  // The portal a rect or disc primitive covers (its material and light play no part).
  static Portal of(const Primitive& body);
  static Portal triangle(const Vec3& a, const Vec3& b, const Vec3& c);

  // A uniform point of the portal.
  Vec3 sample(double u1, double u2) const;
  // The distance t > 0 along unit d from o to where the ray crosses the portal, 0 if it
  // does not (or runs in its plane).
  double crossing(const Vec3& o, const Vec3& d) const;
  // The farthest corner's distance from the centre (for bounds).
  double reach() const;
};

class PortalSet {
 public:
  void clear() { portals_.clear(); }
  // Keeps the kMaxPortals largest of `candidates`.
  void assign(std::vector<Portal> candidates);
  bool empty() const { return portals_.empty(); }
  const std::vector<Portal>& portals() const { return portals_; }

  // Next-event estimation uses the portals for a sky (the sun's own cone is narrower than
  // any window: it is sampled as it is).
  bool serve_from(const Light& light) const;
  // A direction towards sky `light` from x: u3 chooses the technique; through a portal
  // (u4 picks it, u1 and u2 the point) or `table_w`, the sky's own sample drawn with u1,
  // u2. `pdf` receives the mixture's density per steradian at the direction returned.
  Vec3 aim(const Light& light, const Vec3& x, const Vec3& table_w, double u1, double u2, double u3,
           double u4, double& pdf) const;
  // The mixture's density per steradian of direction w (unit, towards the sky) from x.
  double pdf(const Light& light, const Vec3& x, const Vec3& w) const;

  // Forward starts along unit direction d: a point of a portal chosen by its area
  // projected along d (u_pick), uniform on it (u1, u2); false where no portal shows any
  // area along d.
  // `total`: projected_area(d).
  bool sample_line(const Vec3& d, double total, double u_pick, double u1, double u2,
                   Vec3& through) const;
  // The sum of the portals' areas projected along d, and the number of portals the ray
  // from p along d crosses.
  double projected_area(const Vec3& d) const;
  int crossings(const Vec3& p, const Vec3& d) const;

 private:
  // The weight of portal k in next-event estimation from x: its area over the squared
  // distance (softened near it), more when seen face on. Any positive weights are
  // unbiased; these follow the solid angle.
  double weight_from(const Portal& p, const Vec3& x) const;
  // Every portal's weight from x into `weight` (kMaxPortals of room), and their sum.
  double weights_from(const Vec3& x, double* weight) const;
  // The portal technique's density of w from x, given the weights and their sum; the
  // mixture's, given that.
  double portal_pdf(const Vec3& x, const Vec3& w, const double* weight, double total) const;
  double mixture(const Light& light, double portal_pdf, const Vec3& w) const;
  std::vector<Portal> portals_;
};

}  // namespace stokeslux
