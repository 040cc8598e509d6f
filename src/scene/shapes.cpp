#include "scene/shapes.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace stokeslux {

Primitive make_rect(const Vec3& center, const Vec3& u, const Vec3& v, int material,
                    bool two_sided) {
  Primitive p;
  p.kind = ShapeKind::rect;
  p.center = center;
  p.half_u = length(u);
  p.half_v = length(v);
  p.u_axis = u / p.half_u;
  p.v_axis = v / p.half_v;
  p.normal = normalize(cross(u, v));
  p.material = material;
  p.two_sided = two_sided;
  return p;
}

Primitive make_disc(const Vec3& center, const Vec3& normal, double radius, int material) {
  Primitive p;
  p.kind = ShapeKind::disc;
  p.center = center;
  p.normal = normalize(normal);
  orthonormal_basis(p.normal, p.u_axis, p.v_axis);
  p.radius = radius;
  p.material = material;
  return p;
}

Primitive make_sphere(const Vec3& center, double radius, bool inward, int material) {
  Primitive p;
  p.kind = ShapeKind::sphere;
  p.center = center;
  p.radius = radius;
  p.inward = inward;
  p.two_sided = false;
  p.material = material;
  return p;
}

double hit_distance(const Primitive& p, const Ray& ray, double t_min, double t_max) {
  switch (p.kind) {
    case ShapeKind::rect:
    case ShapeKind::disc: {
      const double denom = dot(ray.dir, p.normal);
      if (denom == 0) return kInfinity;
      const double t = dot(p.center - ray.origin, p.normal) / denom;
      if (!(t > t_min && t < t_max)) return kInfinity;
      const Vec3 local = ray.origin + t * ray.dir - p.center;
      if (p.kind == ShapeKind::rect) {
        if (std::fabs(dot(local, p.u_axis)) > p.half_u) return kInfinity;
        if (std::fabs(dot(local, p.v_axis)) > p.half_v) return kInfinity;
      } else if (length_squared(local) > p.radius * p.radius) {
        return kInfinity;
      }
      return t;
    }
    case ShapeKind::sphere: {
      // |o + t d - c|^2 = r^2 with |d| = 1; the half-b form with the stable root choice.
      const Vec3 oc = ray.origin - p.center;
      const double b = dot(oc, ray.dir);
      const double c = length_squared(oc) - p.radius * p.radius;
      const double disc = b * b - c;
      if (disc < 0) return kInfinity;
      const double sq = std::sqrt(disc);
      const double q = b > 0 ? -b - sq : -b + sq;  // the root of larger magnitude
      double t0 = q, t1 = q != 0 ? c / q : 0;
      if (t0 > t1) std::swap(t0, t1);
      const double t = t0 > t_min ? t0 : t1;
      return t > t_min && t < t_max ? t : kInfinity;
    }
  }
  return kInfinity;
}

bool intersect(const Primitive& p, const Ray& ray, double t_min, double t_max, Hit& hit) {
  const double t = hit_distance(p, ray, t_min, std::min(t_max, hit.t));
  if (t == kInfinity) return false;
  hit.t = t;
  hit.point = ray.origin + t * ray.dir;
  if (p.kind == ShapeKind::sphere) {
    const Vec3 outward = (hit.point - p.center) / p.radius;
    hit.normal = p.inward ? -outward : outward;
    Vec3 b;
    orthonormal_basis(hit.normal, hit.tangent, b);
  } else {
    hit.normal = p.normal;
    hit.tangent = p.u_axis;
  }
  hit.front = dot(ray.dir, hit.normal) < 0;
  return true;
}

}  // namespace stokeslux
