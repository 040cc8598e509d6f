#include "scene/scene.h"

#include "optics/interaction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sampling.h"

namespace stokeslux {

namespace {

// Every surface as balls that hold it: each primitive's centre with the radius of its
// extent, and every mesh vertex.
template <class Visit>
void for_each_surface_ball(const Scene& s, Visit&& visit) {
  for (const Primitive& p : s.primitives)
    visit(p.center, p.kind == ShapeKind::rect ? std::hypot(p.half_u, p.half_v) : p.radius);
  for (const TriangleMesh& m : s.meshes)
    for (const Vec3& v : m.vertices)
      visit(v, 0.0);
}

}  // namespace

void Scene::prepare_light_selection() {
  // Summed in the lights' order, as the scans before did: the totals are the same doubles.
  light_sums.clear();
  area_light_sums.clear();
  area_light_index.clear();
  double sum = 0, area = 0;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    sum += lights[i].flux;
    light_sums.push_back(sum);
    if (lights[i].has_area()) {
      area += lights[i].flux;
      area_light_sums.push_back(area);
      area_light_index.push_back(static_cast<int>(i));
    }
  }
  light_tree.build(lights);
  infinite_flux = 0;
  for (const Light& l : lights)
    if (l.at_infinity()) infinite_flux += l.flux;
}

double Scene::total_flux() const {
  if (!lights.empty() && light_sums.size() == lights.size()) return light_sums.back();
  double sum = 0;
  for (const Light& l : lights)
    sum += l.flux;
  return sum;
}

namespace {

// The first index whose running sum exceeds target (the last one when rounding leaves
// target at or past the total).
int first_above(const std::vector<double>& sums, double target) {
  const auto it = std::upper_bound(sums.begin(), sums.end(), target);
  return static_cast<int>(
      std::min<std::ptrdiff_t>(it - sums.begin(), static_cast<std::ptrdiff_t>(sums.size()) - 1));
}

}  // namespace

int Scene::pick_light(double u) const {
  if (lights.size() == 1) return 0;
  if (light_sums.size() == lights.size()) return first_above(light_sums, u * light_sums.back());
  double target = u * total_flux();
  for (std::size_t i = 0; i + 1 < lights.size(); ++i) {
    target -= lights[i].flux;
    if (target < 0) return static_cast<int>(i);
  }
  return static_cast<int>(lights.size()) - 1;
}

LightPoint Scene::sample_light_point(const Vec3& x, const Vec3& n, double u_light, double u1,
                                     double u2) const {
  LightPoint p;
  double choice;
  if (!tree_selects()) {
    p.light = pick_light(u_light);
    choice = light_choice(p.light);
  } else {
    // The lights at infinity keep their shares of the flux, the rest goes to the tree;
    // u_light's leftover within its share chooses on.
    const double placed = placed_share();
    const double below_one = std::nextafter(1.0, 0.0);
    if (u_light < placed || infinite_lights.empty()) {
      double pmf;
      p.light = light_tree.sample(x, n, std::min(u_light / placed, below_one), pmf);
      if (p.light < 0) return p;
      choice = placed * pmf;
    } else {
      double target = std::min((u_light - placed) / (1 - placed), below_one) * infinite_flux;
      p.light = infinite_lights.back();
      for (int i : infinite_lights) {
        target -= lights[i].flux;
        if (target < 0) {
          p.light = i;
          break;
        }
      }
      choice = light_choice(p.light);
    }
  }
  const Light& l = lights[p.light];
  if (l.at_infinity()) {
    double pdf;
    p.infinite = true;
    p.dir = l.sample_incoming(u1, u2, pdf);
    p.pdf_dir = choice * pdf;
    return p;
  }
  p.point = l.sample_point(u1, u2);
  p.delta = l.point_like();
  p.pdf_area = p.delta ? choice : choice / l.area();
  return p;
}

double Scene::light_choice(int i, const Vec3& x, const Vec3& n) const {
  if (!tree_selects() || lights[i].at_infinity()) return light_choice(i);
  return placed_share() * light_tree.pmf(x, n, i);
}

Vec3 Scene::infinite_emission_point(const Vec3& d, double u1, double u2) const {
  Vec3 a, b;
  orthonormal_basis(d, a, b);
  double x, y;
  sample_unit_disc(u1, u2, x, y);
  // The disc touches the sphere on the light's side: every ray from it along d that meets
  // the sphere starts outside it.
  return bound_center - bound_radius * d + bound_radius * (x * a + y * b);
}

void Scene::aim_through_portals(LightPoint& lp, const Vec3& x, double u1, double u2, double u3,
                                double u4) const {
  double pdf;
  const Light& l = lights[lp.light];
  lp.dir = portals.aim(l, x, lp.dir, u1, u2, u3, u4, pdf);
  lp.pdf_dir = light_choice(lp.light) * pdf;
}

Vec3 Scene::infinite_start(const Vec3& d, double u1, double u2, double u3, double u4,
                           double& weight) const {
  weight = 1;
  if (portals.empty()) return infinite_emission_point(d, u1, u2);
  // The line's density per unit area of the disc: 1 / (pi R^2) from the disc, n / S
  // through the portals (n of them crossed, S their area projected along d).
  const double disc = std::numbers::pi * bound_radius * bound_radius;
  const double s = portals.projected_area(d);
  const double q = s > 0 ? kPortalFraction : 0.0;
  Vec3 p, through;
  if (u3 < q && portals.sample_line(d, s, u4, u1, u2, through))
    p = through + (dot(bound_center - through, d) - bound_radius) * d;  // on the disc's plane
  else
    p = infinite_emission_point(d, u1, u2);
  // No portal shows any area along d (all edge on): the disc's line alone, weight 1.
  if (q > 0) weight = 1 / (q * portals.crossings(p, d) * disc / s + (1 - q));
  return p;
}

void Scene::prepare_portals() {
  portals.clear();
  if (infinite_lights.empty()) return;
  std::vector<Portal> candidates = openings;
  const auto sheet = [&](int material) { return material >= 0 && materials[material].has_null(); };
  for (const Primitive& p : primitives) {
    if (p.light >= 0 || !p.planar()) continue;
    if (p.portal == 0 || (p.portal < 0 && !sheet(p.material))) continue;
    candidates.push_back(Portal::of(p));
  }
  for (const TriangleMesh& m : meshes) {
    if (m.portal == 0) continue;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (m.portal > 0 || sheet(m.materials[t])) {
        const auto& tri = m.triangles[t];
        candidates.push_back(
            Portal::triangle(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
      }
  }
  portals.assign(std::move(candidates));
}

double Scene::area_flux() const {
  if (light_sums.size() == lights.size())
    return area_light_sums.empty() ? 0.0 : area_light_sums.back();
  double sum = 0;
  for (const Light& l : lights)
    if (l.has_area()) sum += l.flux;
  return sum;
}

LightPoint Scene::sample_area_light_point(double u_light, double u1, double u2) const {
  const double total = area_flux();
  int pick = -1;
  if (light_sums.size() == lights.size()) {
    pick = area_light_index[first_above(area_light_sums, u_light * total)];
  } else {
    double target = u_light * total;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      if (!lights[i].has_area()) continue;
      pick = static_cast<int>(i);
      target -= lights[i].flux;
      if (target < 0) break;
    }
  }
  LightPoint p;
  p.light = pick;
  p.point = lights[pick].sample_point(u1, u2);
  p.pdf_area = lights[pick].flux / total / lights[pick].area();
  return p;
}

std::vector<int> grid_of_detectors(const Scene& scene) {
  std::vector<int> of(scene.detectors.size(), -1);
  for (std::size_t g = 0; g < scene.grids.size(); ++g) {
    const DetectorGrid& grid = scene.grids[g];
    for (std::size_t k = grid.first; k < grid.first + static_cast<std::size_t>(grid.nx) * grid.ny;
         ++k)
      of[k] = static_cast<int>(g);
  }
  return of;
}

std::vector<int> light_breakdown_rows(const Scene& scene) {
  if (scene.lights.size() < 2) return {};
  const std::vector<int> grid_of = grid_of_detectors(scene);
  std::vector<int> rows(scene.detectors.size(), -1);
  int n = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (grid_of[k] < 0) rows[k] = n++;
  if (n == 0 || static_cast<std::size_t>(n) * scene.lights.size() > kMaxLightBreakdown) return {};
  return rows;
}

double daylight_reference(const Scene& scene) {
  if (scene.lights.size() != 1 || scene.lights[0].kind != LightKind::sky) return 0;
  return scene.lights[0].horizontal_illuminance();
}

bool surface_bounds(const Scene& scene, Vec3& lo, Vec3& hi) {
  lo = {kInfinity, kInfinity, kInfinity};
  hi = -lo;
  const auto extend = [&](const Vec3& c, const Vec3& r) {
    lo = {std::min(lo.x, c.x - r.x), std::min(lo.y, c.y - r.y), std::min(lo.z, c.z - r.z)};
    hi = {std::max(hi.x, c.x + r.x), std::max(hi.y, c.y + r.y), std::max(hi.z, c.z + r.z)};
  };
  const auto abs3 = [](const Vec3& v) {
    return Vec3{std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)};
  };
  for (const Primitive& p : scene.primitives) {
    if (p.light >= 0) continue;
    switch (p.kind) {
      case ShapeKind::rect:
        extend(p.center, p.half_u * abs3(p.u_axis) + p.half_v * abs3(p.v_axis));
        break;
      case ShapeKind::disc: {
        // A disc's extent along axis i: r sqrt(1 - n_i^2).
        const Vec3& n = p.normal;
        extend(p.center, p.radius * Vec3{std::sqrt(std::max(0.0, 1 - n.x * n.x)),
                                         std::sqrt(std::max(0.0, 1 - n.y * n.y)),
                                         std::sqrt(std::max(0.0, 1 - n.z * n.z))});
        break;
      }
      default:
        extend(p.center, {p.radius, p.radius, p.radius});
    }
  }
  for (const TriangleMesh& m : scene.meshes)
    for (const Vec3& v : m.vertices)
      extend(v, {0, 0, 0});
  return lo.x <= hi.x;
}

void add_box(Scene& scene, const Vec3& lo, const Vec3& hi, int material, bool inward) {
  scene.boxes.emplace_back(lo, hi, static_cast<int>(scene.primitives.size()));
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Vec3 e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, cc = (a + 2) % 3;  // e[b] x e[cc] = e[a]
    const Vec3 u = h[b] * e[b], v = h[cc] * e[cc];
    for (int side = 0; side < 2; ++side) {
      // The min face's inward normal is +e[a]; u x v gives it.
      const bool plus_normal = (side == 0) == inward;
      const Vec3 center = c + (side == 0 ? -h[a] : h[a]) * e[a];
      scene.primitives.push_back(plus_normal ? make_rect(center, u, v, material, false)
                                             : make_rect(center, v, u, material, false));
    }
  }
}

void Scene::build() {
  accelerator = meshes.empty() ? nullptr : std::make_shared<const MeshAccelerator>(meshes);
  mirrors.clear();
  has_sheets = false;
  for (const Material& m : materials)
    has_sheets = has_sheets || m.has_null();
  std::vector<bool> specular, transmits;
  for (const Material& m : materials) {
    specular.push_back(m.has_delta_reflection());
    transmits.push_back(m.transmits());
  }
  mirrors = build_mirror_planes(primitives, meshes, specular, transmits);
  mirror_tree.build(mirrors, primitives);
  // Point-like lights do not move: their reflected-direction cones are prepared once.
  std::vector<Vec3> fixed;
  mirror_point_slot.assign(lights.size(), -1);
  opening_lights.clear();
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].point_like() && !lights[i].opening.empty())
      opening_lights.push_back(static_cast<int>(i));
  point_like_lights.clear();
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].point_like()) {
      point_like_lights.push_back(static_cast<int>(i));
      mirror_point_slot[i] = static_cast<int>(fixed.size());
      fixed.push_back(lights[i].center);
    }
  // The walks' vertices lie on the surfaces: their box bounds the grids of candidates.
  Vec3 lo{kInfinity, kInfinity, kInfinity}, hi = -lo;
  const auto extend = [&](const Vec3& p, double r) {
    lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
    hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
  };
  for_each_surface_ball(*this, extend);
  const bool bounded = lo.x <= hi.x && std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z);
  if (bounded) {
    const double pad = 1e-6 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1.0});
    extend(lo, pad);
    extend(hi, pad);
  }
  if (!mirror_tree.prepare_points(fixed, 1000000, bounded ? &lo : nullptr, bounded ? &hi : nullptr))
    mirror_point_slot.assign(lights.size(), -1);
  prepare_scene_bounds();
  bound_lights_at_infinity();
  prepare_portals();
  prepare_light_selection();  // once every flux is known (the lights at infinity's above)
}

void Scene::bound_lights_at_infinity() {
  infinite_lights.clear();
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].at_infinity()) infinite_lights.push_back(static_cast<int>(i));
  if (infinite_lights.empty()) return;
  // The bounding sphere: the centre of the box of everything, the farthest point's distance.
  // Everything: the surfaces, the detectors with their discs (the direct estimator's paths
  // cross them) and the point-like lights.
  const auto each_ball = [&](auto&& visit) {
    for_each_surface_ball(*this, visit);
    for (const PointDetector& d : detectors)
      visit(d.position, d.radius);
    for (const Light& l : lights)
      if (l.point_like()) visit(l.center, 0.0);
    for (const Portal& p : openings)  // a line through a portal starts outside the sphere
      visit(p.center, p.reach());
  };
  Vec3 lo{kInfinity, kInfinity, kInfinity}, hi = -lo;
  each_ball([&](const Vec3& p, double r) {
    lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
    hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
  });
  if (!(lo.x <= hi.x)) lo = hi = {0, 0, 0};
  bound_center = 0.5 * (lo + hi);
  double r = 0;
  each_ball(
      [&](const Vec3& p, double radius) { r = std::max(r, length(p - bound_center) + radius); });
  // A margin, and at least a millimetre (a scene of one detector).
  bound_radius = std::max(1e-3, r * (1 + 1e-6) + 1e-6);
  for (int i : infinite_lights)
    lights[i].flux = std::numbers::pi * bound_radius * bound_radius * lights[i].radiance_integral();
}

double Scene::mirror_distance(const MirrorPlane& f, const Ray& ray, double t_max,
                              int& primitive) const {
  if (f.primitive >= 0) {
    primitive = f.primitive;
    return hit_distance(primitives[f.primitive], ray, 1e-9, t_max);
  }
  const double denom = dot(ray.dir, f.normal);
  if (denom == 0) return kInfinity;
  const double t = dot(f.point - ray.origin, f.normal) / denom;
  if (!(t > 1e-9 && t < t_max)) return kInfinity;
  primitive = f.triangle_at(ray.origin + t * ray.dir);
  return primitive < 0 ? kInfinity : t;
}

Hit Scene::intersect(const Ray& ray, int skip, double t_min) const {
  Hit hit;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    if (static_cast<int>(i) == skip && primitives[i].planar()) continue;
    if (stokeslux::intersect(primitives[i], ray, t_min, kInfinity, hit))
      hit.primitive = static_cast<int>(i);
  }
  if (hit.found()) {
    const Primitive& p = primitives[hit.primitive];
    hit.material = p.material;
    hit.light = p.light;
    hit.two_sided = p.two_sided;
  }
  if (accelerator) {
    const long n_prims = static_cast<long>(primitives.size());
    double t;
    int mesh;
    unsigned tri;
    if (accelerator->intersect(ray, t_min, hit.t, skip >= n_prims ? skip - n_prims : -1, t, mesh,
                               tri)) {
      // Embree found the triangle in single precision; the distance to its plane is
      // recomputed in double so that the hit point lies on it.
      const TriangleMesh& m = meshes[mesh];
      const Vec3& n = m.normals[tri];
      const double denom = dot(ray.dir, n);
      const double exact =
          denom != 0 ? dot(m.vertices[m.triangles[tri][0]] - ray.origin, n) / denom : t;
      hit.t = exact > t_min ? exact : t;
      hit.point = ray.origin + hit.t * ray.dir;
      hit.normal = n;
      Vec3 b;
      orthonormal_basis(n, hit.tangent, b);
      hit.front = denom < 0;
      hit.primitive = static_cast<int>(n_prims + accelerator->global_index(mesh, tri));
      hit.material = m.materials[tri];
      hit.light = -1;
      hit.two_sided = true;
    }
  }
  return hit;
}

void Scene::prepare_scene_bounds() {
  bounds_scene.clear();
  all_bound_scene = false;
  Vec3 lo, hi;
  if (!surface_bounds(*this, lo, hi)) return;
  const auto extend = [&](const Vec3& p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  };
  for (const PointDetector& d : detectors)
    extend(d.position);
  for (const Light& l : lights)
    if (l.point_like()) extend(l.center);
  if (!std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z)) return;
  // Round-off in a point on a wall is some 1e-16 of the scene's size; the margin is far
  // above it and far below any distance a shadow ray could be blocked at (t_min 1e-9).
  const Vec3 size = hi - lo;
  const double eps = 1e-12 * (1 + std::max({size.x, size.y, size.z}));
  scene_lo = lo - Vec3{eps, eps, eps};
  scene_hi = hi + Vec3{eps, eps, eps};
  for (const Primitive& p : primitives) {
    bool bounds = p.planar();
    if (bounds) {
      double below = 0, above = 0;
      for (int c = 0; c < 8; ++c) {
        const Vec3 corner{c & 1 ? scene_hi.x : scene_lo.x, c & 2 ? scene_hi.y : scene_lo.y,
                          c & 4 ? scene_hi.z : scene_lo.z};
        const double d = dot(corner - p.center, p.normal);
        below = std::min(below, d);
        above = std::max(above, d);
      }
      bounds = below >= -4 * eps || above <= 4 * eps;
    }
    bounds_scene.push_back(bounds);
  }
  all_bound_scene = std::all_of(bounds_scene.begin(), bounds_scene.end(), [](char b) { return b; });
}

bool Scene::occluded_in_general(const Vec3& from, const Vec3& to, int skip) const {
  // Both ends in the scene's box: the planes that bound it cannot be crossed.
  const bool in_scene =
      bounds_scene.size() == primitives.size() && in_scene_box(from) && in_scene_box(to);
  // An empty convex room (every primitive bounds it) and no triangles: nothing to test,
  // not even the ray to make (occluded() answers that before calling).
  if (in_scene && empty_convex_room()) return false;
  const Vec3 delta = to - from;
  const double dist = length(delta);
  const Ray ray{from, delta / dist};
  // The end point usually lies on a surface (a detector on the floor): stop just short.
  const double t_max = dist * (1 - 1e-9);
  const std::size_t n = in_scene && all_bound_scene ? 0 : primitives.size();
  std::size_t box = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (box < boxes.size() && static_cast<int>(i) == boxes[box].first) {
      if (boxes[box].holds(from) && boxes[box].holds(to)) {
        i += 5;  // the loop's ++i passes the sixth face
        ++box;
        continue;
      }
      ++box;
    }
    if (in_scene && bounds_scene[i]) continue;
    if (static_cast<int>(i) == skip && primitives[i].planar()) continue;
    if (hit_distance(primitives[i], ray, 1e-9, t_max) != kInfinity) return true;
  }
  if (accelerator) {
    // Single precision: stop 10 micrometres short of the end point lying on a triangle.
    const long n_prims = static_cast<long>(primitives.size());
    return accelerator->occluded(ray, 1e-9, t_max - 1e-5, skip >= n_prims ? skip - n_prims : -1);
  }
  return false;
}

}  // namespace stokeslux

namespace stokeslux {

SegmentTransmission Scene::transmission_through_sheets(const Vec3& from, const Vec3& to, int skip,
                                                       bool light_towards_from) const {
  SegmentTransmission out;
  out.m = Mueller::identity();
  const Vec3 delta = to - from;
  const double dist = length(delta);
  const Vec3 dir = delta / dist;
  const Vec3 light_dir = light_towards_from ? -dir : dir;
  out.frame = make_frame(light_dir, {1, 0, 0});
  // Walk the segment from surface to surface: a sheet passes the light with its matrix,
  // anything else blocks it. The end point usually lies on a surface: stop just short.
  Vec3 origin = from;
  int prim = skip;
  double left = dist;
  for (int crossing = 0; crossing < 64; ++crossing) {
    const Hit hit = intersect({origin, dir}, prim);
    if (!hit.found() || hit.t >= left * (1 - 1e-9) - 1e-9) return out;
    if (hit.material < 0 || !materials[hit.material].has_null()) {
      out.blocked = true;
      return out;
    }
    const SurfaceFrame sf = hit.surface();
    const LobeValue v = materials[hit.material].null_transmission(sf, light_dir);
    const Vec3 axis = sf.axis(light_dir);
    // The crossing's matrix in the segment's frame: R(axis -> ref) M R(ref -> axis).
    const Mueller here =
        reframe(v.m, light_dir, axis, out.frame.ref, light_dir, axis, out.frame.ref);
    // Crossings met from `from` outward come last for light arriving at `from`.
    out.m = light_towards_from ? out.m * here : here * out.m;
    out.scalar *= v.scalar;
    out.identity = false;
    if (v.scalar <= 0 && out.m(0, 0) <= 0) {
      out.blocked = true;
      return out;
    }
    origin = hit.point;
    prim = hit.primitive;
    left -= hit.t;
  }
  out.blocked = true;  // more sheets than any real assembly has: treat as opaque
  return out;
}

bool maintenance_applies(const Scene& scene, double mf) {
  return mf < 1 && std::any_of(scene.lights.begin(), scene.lights.end(),
                               [](const Light& l) { return !l.at_infinity(); });
}

bool has_daylight(const Scene& scene) {
  return std::any_of(scene.lights.begin(), scene.lights.end(),
                     [](const Light& l) { return l.at_infinity(); });
}

}  // namespace stokeslux
