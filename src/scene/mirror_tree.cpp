#include "scene/mirror_tree.h"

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
  if (planes.empty()) return;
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
  if (hi - lo > 4) {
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
  const Vec3 to_x = x - n.center, to_l = L - n.center;
  const double dx = length(to_x), dl = length(to_l);
  if (dx <= n.radius || dl <= n.radius) return true;  // no bound from inside the sphere
  const Vec3 sum = to_x / dx + to_l / dl;
  const double len = length(sum);
  const double q = 2 * n.radius * (1 / dx + 1 / dl) / len;  // sin of the half vector's spread
  if (q >= 1) return true;                                  // the half vector is not bounded
  // |cos| of the line angle between the half vector and the axis against cos(cone + spread).
  const double c = std::fabs(dot(sum, n.axis)) / len;
  return c >= n.cos_cone * std::sqrt(1 - q * q) - n.sin_cone * q;
}

}  // namespace stokeslux
