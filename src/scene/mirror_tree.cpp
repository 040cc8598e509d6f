#include "scene/mirror_tree.h"
#include "core/fast_tls.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stokeslux {

namespace {

// The angle between two lines (directions up to sign).
double line_angle(const Vec3& a, const Vec3& b) {
  return std::acos(std::min(1.0, std::fabs(dot(a, b))));
}

}  // namespace

void MirrorTree::build(const std::vector<MirrorPlane>& planes,
                       const std::vector<Primitive>& primitives) {
  nodes_.clear();
  order_.clear();
  centers_.clear();
  normals_.clear();
  radii_.clear();
  // A few planes are tried faster one by one than through a tree (a box has six).
  if (planes.size() <= kMinPlanes) return;
  for (const MirrorPlane& p : planes) {
    Vec3 c = p.point;
    double r = 0;
    if (p.primitive >= 0) {
      const Primitive& q = primitives[p.primitive];
      c = q.center;
      r = q.kind == ShapeKind::rect ? std::hypot(q.half_u, q.half_v) : q.radius;
    } else {
      // Every corner of the plane's triangles, back in world coordinates.
      Vec3 sum;
      int n = 0;
      auto world = [&](double u, double v) { return p.point + u * p.axis_u + v * p.axis_v; };
      for (const auto& k : p.corners)
        for (int j = 0; j < 3; ++j, ++n)
          sum += world(k[2 * j], k[2 * j + 1]);
      c = sum / n;
      for (const auto& k : p.corners)
        for (int j = 0; j < 3; ++j)
          r = std::max(r, length(world(k[2 * j], k[2 * j + 1]) - c));
    }
    centers_.push_back(c);
    radii_.push_back(r * (1 + 1e-9) + 1e-12);
    normals_.push_back(p.normal);
  }
  std::vector<int> items(planes.size());
  for (std::size_t i = 0; i < items.size(); ++i)
    items[i] = static_cast<int>(i);
  nodes_.reserve(2 * planes.size());
  build_node(items, 0, static_cast<int>(items.size()));
  order_ = items;
}

int MirrorTree::build_node(std::vector<int>& items, int lo, int hi) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  // Bounding sphere around the members' spheres (centroid, then the farthest reach).
  Vec3 c;
  for (int i = lo; i < hi; ++i)
    c += centers_[items[i]];
  c = c / (hi - lo);
  double r = 0;
  Vec3 axis;
  const Vec3 first = normals_[items[lo]];
  for (int i = lo; i < hi; ++i) {
    r = std::max(r, length(centers_[items[i]] - c) + radii_[items[i]]);
    const Vec3& n = normals_[items[i]];
    axis += dot(n, first) < 0 ? -n : n;
  }
  axis = length(axis) > 1e-12 ? normalize(axis) : first;
  double cone = 0;
  for (int i = lo; i < hi; ++i)
    cone = std::max(cone, line_angle(axis, normals_[items[i]]));
  Node node;
  node.center = c;
  node.radius = r;
  node.axis = axis;
  node.cos_cone = std::cos(std::min(cone + 1e-9, std::numbers::pi / 2));
  node.sin_cone = std::sin(std::min(cone + 1e-9, std::numbers::pi / 2));
  node.first = lo;
  node.count = hi - lo;
  if (hi - lo > 1) {
    // Split at the median along the widest extent of the centres.
    Vec3 lo_b{1e300, 1e300, 1e300}, hi_b{-1e300, -1e300, -1e300};
    for (int i = lo; i < hi; ++i) {
      const Vec3& p = centers_[items[i]];
      lo_b = {std::min(lo_b.x, p.x), std::min(lo_b.y, p.y), std::min(lo_b.z, p.z)};
      hi_b = {std::max(hi_b.x, p.x), std::max(hi_b.y, p.y), std::max(hi_b.z, p.z)};
    }
    const Vec3 e = hi_b - lo_b;
    const int axis_k = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    const int mid = (lo + hi) / 2;
    std::nth_element(items.begin() + lo, items.begin() + mid, items.begin() + hi,
                     [&](int a, int b) { return centers_[a][axis_k] < centers_[b][axis_k]; });
    node.left = build_node(items, lo, mid);
    node.right = build_node(items, mid, hi);
  }
  nodes_[index] = node;
  return index;
}

bool MirrorTree::may_reflect(const Node& n, const Vec3& x, const Vec3& L) const {
  const Vec3& center = n.center;
  const Vec3& axis = n.axis;
  const double radius = n.radius;
  const Vec3 to_x = x - center, to_l = L - center;
  const double r2 = radius * radius;
  const double dx2 = length_squared(to_x), dl2 = length_squared(to_l);
  if (dx2 <= r2 || dl2 <= r2) return true;  // no bound from inside the sphere
  const double inv_dx = 1 / std::sqrt(dx2), inv_dl = 1 / std::sqrt(dl2);
  const Vec3 u = to_x * inv_dx, v = to_l * inv_dl;
  // e bounds how far u + v (and u - v) move over the node's points: from the points of a
  // sphere of radius r, the direction to a point at distance d turns by at most
  // b = asin(r / d), a chord of 2 sin(b / 2) = (r / d) / cos(b / 2), at most 1.0353 r / d
  // while r / d <= 1/2 (cos(b / 2) >= cos 15 degrees).
  const auto chord = [](double s) {
    return s <= 0.5 ? 1.0353 * s : std::sqrt(std::max(0.0, 2 - 2 * std::sqrt(1 - s * s)));
  };
  const double e = chord(radius * inv_dx) + chord(radius * inv_dl);
  const Vec3 sum = u + v;
  const double len2 = length_squared(sum);
  // The half vector (u + v) / |u + v| turns by at most asin(q), q = e / |u + v|, over the
  // node: a plane can reflect only if its normal is within the cone's angle plus that of
  // the half vector. All in cosines, the normals taken as lines (n and -n alike), and
  // multiplied through by |u + v| (no division).
  if (e * e < len2) {
    const double c = std::fabs(dot(sum, axis));
    if (c < n.cos_cone * std::sqrt(len2 - e * e) - n.sin_cone * e) return false;
  }
  const double len = std::sqrt(len2);
  // Same side: a plane with normal m reflects only if x and L lie on the same side of it,
  // (m.u)(m.v) > 0, that is |m.(u + v)| > |m.(u - v)|. With u + v short (x and L seen in
  // nearly opposite directions, where the half-vector bound fails) m must be nearly
  // perpendicular to u - v. Skip when even the cone's normal closest to that perpendicular
  // keeps |m.(u - v)| above any |m.(u + v)|. |u - v|^2 = 4 - |u + v|^2 for unit u, v.
  const double len_d = std::sqrt(std::max(0.0, 4 - len2));
  if (len_d > 0) {
    const Vec3 diff = u - v;
    const double cos_phi = std::min(1.0, std::fabs(dot(diff, axis)) / len_d);
    const double sin_phi = std::sqrt(std::max(0.0, 1 - cos_phi * cos_phi));
    // The smallest |cos| between a normal of the cone and u - v: cos(min(phi + cone, 90°)).
    const double least = std::max(0.0, cos_phi * n.cos_cone - sin_phi * n.sin_cone);
    if (len_d * least - e > len + e) return false;
  }
  return true;
}

bool MirrorTree::prepare_points(const std::vector<Vec3>& points, std::size_t max_entries,
                                const Vec3* lo, const Vec3* hi) {
  point_cones_.clear();
  grids_.reset();
  if (nodes_.empty() || points.empty() || points.size() * nodes_.size() > max_entries) return false;
  point_cones_.resize(points.size() * nodes_.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      const Node& n = nodes_[k];
      DirectionCone& c = point_cones_[i * nodes_.size() + k];
      c.center = n.center;
      c.radius = n.radius;
      const Vec3 from = n.center - points[i];
      const double d = length(from);
      if (d <= n.radius) continue;  // the point inside the node's sphere: unbounded
      // Light from L arrives at the node's points within asin(r / d) of w; reflection in a
      // plane is an isometry, and planes whose normals (as lines) are within theta of the
      // axis turn a reflected direction by at most 2 theta: within 2 theta + asin(r / d)
      // of w reflected in the axis.
      const Vec3 w = from / d;
      const double theta = std::atan2(n.sin_cone, n.cos_cone);
      const double spread = 2 * theta + std::asin(std::min(1.0, n.radius / d)) + 1e-9;
      if (spread >= std::numbers::pi) continue;
      c.axis = normalize(w - 2 * dot(w, n.axis) * n.axis);
      c.wide_sin2 = spread >= std::numbers::pi / 2 ? std::sin(spread) * std::sin(spread) : 2.0;
      c.cos_cone = std::cos(spread);
      c.sin_cone = std::sin(spread);
    }
  if (lo && hi) {
    const std::size_t cells = std::min<std::size_t>(1 << 18, (1 << 22) / points.size());
    if (cells >= 64) {
      grids_ = std::make_shared<Grids>();
      for (std::size_t i = 0; i < points.size(); ++i)
        grids_->per_point.push_back(
            std::make_unique<CandidateGrid>(*lo, *hi, cells, &grids_->budget));
    }
  }
  return true;
}

long MirrorTree::collect(int fixed, const Vec3& x, double extra, std::vector<int>& out) const {
  const DirectionCone* cones = &point_cones_[fixed * nodes_.size()];
  // The traversal of for_each_candidate, in the same order.
  return traverse([&](int k) { return may_reach(cones[k], x, extra); },
                  [&](int k) { out.push_back(k); });
}

const std::vector<int>* MirrorTree::cell_candidates(int fixed, const Vec3& x) const {
  if (!grids_ || point_cones_.empty()) return nullptr;
  const CandidateGrid& grid = *grids_->per_point[fixed];
  const long cell = grid.cell_of(x);
  if (cell < 0) return nullptr;
  STOKESLUX_FAST_TLS thread_local std::vector<int> scratch;
  return &grid.list(
      cell,
      [&](std::vector<int>& out) {
        collect(fixed, grid.cell_center(cell), grid.cell_reach(), out);
      },
      scratch);
}

bool MirrorTree::may_reach(const DirectionCone& c, const Vec3& x, double extra) {
  if (c.cos_cone <= -1) return true;
  // A point within `extra` of x lies within asin((r + extra) / d) of the direction from the
  // centre to x, seen from the node's points: the node's sphere widened by extra.
  const double radius = c.radius + extra;
  const Vec3 to_x = x - c.center;
  const double d2 = length_squared(to_x), r2 = radius * radius;
  if (d2 <= r2) return true;
  // From the node's points x lies within asin(r / d) of its direction from the centre:
  // reachable only if that direction is within the cone's angle plus asin(r / d) of the
  // axis. cos(a + b) = cos a cos b - sin a sin b, multiplied through by d.
  // Past 180 degrees every direction is reachable: a + asin(r / d) >= pi, only for a cone
  // wider than 90 degrees, where it reads r^2 >= d^2 sin^2(pi - a).
  if (r2 >= d2 * c.wide_sin2) return true;
  return dot(to_x, c.axis) >= c.cos_cone * std::sqrt(d2 - r2) - c.sin_cone * radius;
}

}  // namespace stokeslux
