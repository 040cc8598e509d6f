#include "scene/light_tree.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stokeslux {

namespace {

constexpr double kPi = std::numbers::pi;

double safe_sqrt(double x) {
  return std::sqrt(std::max(0.0, x));
}

// cos and sin of max(0, a - b) from those of a and b (angles in [0, pi]).
double cos_sub_clamped(double sin_a, double cos_a, double sin_b, double cos_b) {
  if (cos_a > cos_b) return 1;  // a < b
  return cos_a * cos_b + sin_a * sin_b;
}
double sin_sub_clamped(double sin_a, double cos_a, double sin_b, double cos_b) {
  if (cos_a > cos_b) return 0;
  return sin_a * cos_b - cos_a * sin_b;
}

// The widening of a union's cone against rounding: it must hold both cones.
constexpr double kConeSlack = 1e-9;

}  // namespace

DirectionCone cone_union(const DirectionCone& a, const DirectionCone& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const double theta_a = std::acos(std::clamp(a.cos_theta, -1.0, 1.0));
  const double theta_b = std::acos(std::clamp(b.cos_theta, -1.0, 1.0));
  const double theta_d = std::acos(std::clamp(dot(a.w, b.w), -1.0, 1.0));
  if (std::min(theta_d + theta_b, kPi) <= theta_a) return a;
  if (std::min(theta_d + theta_a, kPi) <= theta_b) return b;
  // The cone from a's far edge to b's: half the sum of the angles, its axis a's turned
  // towards b by what is left of the half-angle beyond a's.
  const double theta_o = (theta_a + theta_d + theta_b) / 2 + kConeSlack;
  if (theta_o >= kPi) return {a.w, -1};
  const Vec3 wr = cross(a.w, b.w);
  if (length_squared(wr) == 0) return {a.w, -1};
  const Vec3 k = normalize(wr);  // a.w is perpendicular to k: Rodrigues without its last term
  const double theta_r = theta_o - theta_a;
  const Vec3 w = normalize(a.w * std::cos(theta_r) + cross(k, a.w) * std::sin(theta_r));
  return {w, std::cos(theta_o)};
}

LightBounds bounds_union(const LightBounds& a, const LightBounds& b) {
  if (a.phi == 0) return b;
  if (b.phi == 0) return a;
  LightBounds u;
  u.lo = {std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)};
  u.hi = {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)};
  u.phi = a.phi + b.phi;
  u.axis = cone_union(a.axis, b.axis);
  u.cos_theta_e = std::min(a.cos_theta_e, b.cos_theta_e);
  u.prepare();
  return u;
}

LightBounds light_bounds(const Light& l) {
  LightBounds b;
  if (l.at_infinity() || !(l.flux > 0)) return b;
  switch (l.kind) {
    case LightKind::rect:
    case LightKind::disc: {
      // Per axis, the half-extent of the face: |u_i| a + |v_i| b (rect), r sqrt(1 - n_i^2)
      // (disc).
      const auto half = [&](double u, double v, double n) {
        return l.kind == LightKind::rect ? std::fabs(u) * l.half_u + std::fabs(v) * l.half_v
                                         : l.radius * safe_sqrt(1 - n * n);
      };
      const Vec3 h{half(l.u_axis.x, l.v_axis.x, l.normal.x),
                   half(l.u_axis.y, l.v_axis.y, l.normal.y),
                   half(l.u_axis.z, l.v_axis.z, l.normal.z)};
      b.lo = l.center - h;
      b.hi = l.center + h;
      b.phi = l.flux / kPi;  // L A: the intensity along the normal
      b.axis = {l.normal, 1};
      b.cos_theta_e = 0;  // the cosine reaches pi / 2 from the normal
      break;
    }
    case LightKind::point:
      b.lo = b.hi = l.center;
      b.phi = l.flux / (4 * kPi);
      b.axis = {{0, 0, 1}, -1};
      b.cos_theta_e = 1;
      break;
    case LightKind::luminaire: {
      b.lo = b.hi = l.center;
      double c, g, lo, hi;
      b.phi = l.flux * l.photometry->peak(c, g) / l.photometry->flux();
      l.photometry->lit_gamma_range(lo, hi);
      if (!(lo <= hi) || !(b.phi > 0)) return LightBounds{};
      // The narrower of the cones about the nadir (local -z) and the zenith holding every
      // lit direction (widened a little: a direction on the rim may round outside), and
      // nothing beyond it: a point's distribution is its cone.
      const double deg = kPi / 180, slack = 1e-6;
      if (hi >= 180 && lo <= 0)
        b.axis = {-l.normal, -1};
      else if (hi <= 180 - lo)
        b.axis = {-l.normal, std::cos(std::min(hi * deg + slack, kPi))};
      else
        b.axis = {l.normal, std::cos(std::min((180 - lo) * deg + slack, kPi))};
      b.cos_theta_e = 1;
      break;
    }
    case LightKind::sky:
    case LightKind::sun:
      break;
  }
  b.prepare();
  return b;
}

void LightBounds::prepare() {
  center = 0.5 * (lo + hi);
  radius = 0.5 * length(hi - lo);
  axis.cos_theta = std::clamp(axis.cos_theta, -1.0, 1.0);
  sin_theta_o = safe_sqrt(1 - axis.cos_theta * axis.cos_theta);
}

double LightBounds::importance(const Vec3& p, const Vec3& n) const {
  if (!(phi > 0)) return 0;
  const Vec3 to_p = p - center;
  const double dist2 = length_squared(to_p), r2 = radius * radius;
  // Inside the node, a distance of its size; never below a micrometre (a point on a
  // point-like light).
  const double d2 = std::max({dist2, r2, 1e-12});
  if (dist2 == 0) return phi / d2;
  const double inv_dist = 1 / std::sqrt(dist2);
  const Vec3 wi = to_p * inv_dist;
  // theta_b: the half-angle the box's bounding sphere subtends at p (every direction
  // when p is inside it).
  double cos_b = -1, sin_b = 0;
  if (dist2 > r2) {
    sin_b = radius * inv_dist;
    cos_b = std::sqrt(1 - sin_b * sin_b);
  }
  // theta' = max(0, theta_w - theta_o - theta_b): how far p lies outside the cone of
  // emitting directions, at best (1 inside it, the common case, without a root).
  double cos_p = 1;
  const double cos_w = dot(axis.w, wi);
  if (cos_w < axis.cos_theta) {
    const double sin_w = safe_sqrt(1 - cos_w * cos_w);
    const double cos_x = cos_sub_clamped(sin_w, cos_w, sin_theta_o, axis.cos_theta);
    const double sin_x = sin_sub_clamped(sin_w, cos_w, sin_theta_o, axis.cos_theta);
    cos_p = cos_sub_clamped(sin_x, cos_x, sin_b, cos_b);
    if (cos_p < cos_theta_e) return 0;
  }
  // The receiving surface's cosine, at best over the node (either side receives).
  const double cos_i = std::fabs(dot(wi, n));
  const double cos_pi =
      cos_i >= cos_b ? 1 : cos_sub_clamped(safe_sqrt(1 - cos_i * cos_i), cos_i, sin_b, cos_b);
  return std::max(0.0, phi * cos_p * cos_pi / d2);
}

void LightTree::build(const std::vector<Light>& lights) {
  clear();
  std::vector<std::pair<LightBounds, int>> items;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const LightBounds b = light_bounds(lights[i]);
    if (b.phi > 0) items.emplace_back(b, static_cast<int>(i));
  }
  trail_.assign(lights.size(), 0);
  held_.assign(lights.size(), 0);
  count_ = static_cast<int>(items.size());
  if (items.empty()) return;
  nodes_.reserve(2 * items.size());
  build_node(items, 0, items.size(), 0, 0);
}

int LightTree::build_node(std::vector<std::pair<LightBounds, int>>& items, std::size_t lo,
                          std::size_t hi, std::uint64_t trail, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  if (hi - lo == 1) {
    nodes_[index].bounds = items[lo].first;
    nodes_[index].light = items[lo].second;
    trail_[items[lo].second] = trail;
    held_[items[lo].second] = 1;
    return index;
  }
  // Halves by count along the widest spread of the lights' centres: a balanced tree (depth
  // log2 of the count, within the 64 bits of a trail) whose nodes are compact in space.
  Vec3 cmin{1e300, 1e300, 1e300}, cmax = -cmin;
  for (std::size_t i = lo; i < hi; ++i) {
    const Vec3& c = items[i].first.center;
    cmin = {std::min(cmin.x, c.x), std::min(cmin.y, c.y), std::min(cmin.z, c.z)};
    cmax = {std::max(cmax.x, c.x), std::max(cmax.y, c.y), std::max(cmax.z, c.z)};
  }
  const Vec3 extent = cmax - cmin;
  const int axis =
      extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  std::stable_sort(
      items.begin() + static_cast<std::ptrdiff_t>(lo),
      items.begin() + static_cast<std::ptrdiff_t>(hi),
      [axis](const auto& a, const auto& b) { return a.first.center[axis] < b.first.center[axis]; });
  const std::size_t mid = (lo + hi) / 2;
  build_node(items, lo, mid, trail, depth + 1);
  const int second = build_node(items, mid, hi, trail | (std::uint64_t{1} << depth), depth + 1);
  nodes_[index].second = second;
  nodes_[index].bounds = bounds_union(nodes_[index + 1].bounds, nodes_[second].bounds);
  return index;
}

double LightTree::first_share(int index, const Vec3& p, const Vec3& n) const {
  const double a = nodes_[index + 1].bounds.importance(p, n);
  const double b = nodes_[nodes_[index].second].bounds.importance(p, n);
  return a + b > 0 ? a / (a + b) : -1;
}

int LightTree::sample(const Vec3& p, const Vec3& n, double u, double& pmf) const {
  pmf = 0;
  if (nodes_.empty()) return -1;
  const double below_one = std::nextafter(1.0, 0.0);
  double prob = 1;
  int index = 0;
  if (nodes_[0].light >= 0) {
    if (!(nodes_[0].bounds.importance(p, n) > 0)) return -1;
    pmf = 1;
    return nodes_[0].light;
  }
  while (nodes_[index].light < 0) {
    const double first = first_share(index, p, n);
    if (first < 0) return -1;
    if (u < first) {
      u = std::min(u / first, below_one);
      prob *= first;
      index = index + 1;
    } else {
      u = std::min((u - first) / (1 - first), below_one);
      prob *= 1 - first;
      index = nodes_[index].second;
    }
  }
  pmf = prob;
  return nodes_[index].light;
}

double LightTree::pmf(const Vec3& p, const Vec3& n, int light) const {
  if (light < 0 || static_cast<std::size_t>(light) >= held_.size() || !held_[light]) return 0;
  if (nodes_[0].light >= 0) return nodes_[0].bounds.importance(p, n) > 0 ? 1 : 0;
  // The same products as sample(), in the same order.
  std::uint64_t trail = trail_[light];
  double prob = 1;
  int index = 0;
  while (nodes_[index].light < 0) {
    const double first = first_share(index, p, n);
    if (first < 0) return 0;
    if (trail & 1) {
      prob *= 1 - first;
      index = nodes_[index].second;
    } else {
      prob *= first;
      index = index + 1;
    }
    trail >>= 1;
  }
  return prob;
}

}  // namespace stokeslux
