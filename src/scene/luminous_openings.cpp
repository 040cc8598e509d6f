#include "scene/luminous_openings.h"

#include <cmath>
#include <limits>

#include "scene/scene.h"

namespace stokeslux {

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// The opening in the light's local frame (x along length, y along width, z up from its
// bottom at the light's centre): the distance to its first luminous face along (o, d), or
// kNone.
double enter(const LuminousOpening& op, const Vec3& o, const Vec3& d, double t_max) {
  double best = kNone;
  const double h = std::max(0.0, op.height);
  // The bottom, z = 0, seen from below: the ray rises through it.
  if (d.z > 0 && o.z < 0) {
    const double t = -o.z / d.z;
    const double x = o.x + t * d.x, y = o.y + t * d.y;
    const bool inside = op.round ? 4 * (x * x + y * y) <= op.width * op.width
                                 : 2 * std::fabs(x) <= op.length && 2 * std::fabs(y) <= op.width;
    if (inside && t > 0 && t < t_max) best = t;
  }
  if (!(h > 0)) return best;
  const auto in_height = [&](double t) {
    const double z = o.z + t * d.z;
    return t > 0 && t < std::min(t_max, best) && z >= 0 && z <= h;
  };
  if (op.round) {
    // The side: x^2 + y^2 = r^2, entered from outside.
    const double r2 = op.width * op.width / 4;
    const double a = d.x * d.x + d.y * d.y, b = o.x * d.x + o.y * d.y,
                 c = o.x * o.x + o.y * o.y - r2;
    if (a > 0 && c > 0 && b < 0) {
      const double disc = b * b - a * c;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / a;
        if (in_height(t)) best = t;
      }
    }
    return best;
  }
  // The four sides x = +-length / 2, y = +-width / 2, each entered from outside.
  const double half[2] = {op.length / 2, op.width / 2};
  const double oc[2] = {o.x, o.y}, dc[2] = {d.x, d.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (dc[axis] == 0 || std::fabs(oc[axis]) <= half[axis]) continue;
    const double face = oc[axis] > 0 ? half[axis] : -half[axis];
    if ((face - oc[axis]) * dc[axis] <= 0) continue;  // moving away from it
    const double t = (face - oc[axis]) / dc[axis];
    const double other = oc[1 - axis] + t * dc[1 - axis];
    if (std::fabs(other) <= half[1 - axis] && in_height(t)) best = t;
  }
  return best;
}

}  // namespace

OpeningHit hit_opening(const Scene& scene, const Vec3& origin, const Vec3& dir, double t_max) {
  OpeningHit out;
  double nearest = t_max;
  for (int i : scene.opening_lights) {
    const Light& l = scene.lights[i];
    const LuminousOpening& op = l.opening;
    // A sphere around the opening first: most rays pass far from most luminaires.
    const double reach =
        0.5 * std::sqrt(op.length * op.length + op.width * op.width) + std::max(0.0, op.height);
    const Vec3 to = l.center - origin;
    const double along = dot(to, dir);
    if (along + reach < 0 || along - reach > nearest || dot(to, to) - along * along > reach * reach)
      continue;
    const double t = enter(op, l.to_local(origin - l.center), l.to_local(dir), nearest);
    if (t < nearest) {
      nearest = t;
      out = {i, t};
    }
  }
  return out;
}

double opening_luminance(const Light& light, const Vec3& w) {
  const double area = light.opening.projected_area(light.to_local(w));
  return area > 0 ? light.flux * light.emission_kernel(w) / area : 0.0;
}

}  // namespace stokeslux
