#pragma once
// Light sources. A disc light is a Lambertian emitter of given flux on its front side,
// unpolarized (MODEL.md section 6): radiance L = flux / (pi * area), emitted intensity per
// unit flux cos(theta) / pi, the n = 0 kernel of the local estimate (eq. 19-20).

#include <numbers>

#include "core/sampling.h"
#include "core/vec3.h"

namespace stokeslux {

struct DiscLight {
  Vec3 center;
  Vec3 normal;  // unit; light leaves on this side
  double radius = 0;
  double flux = 0;      // lumens
  Vec3 u_axis, v_axis;  // unit, in the disc's plane

  static DiscLight make(const Vec3& center, const Vec3& normal, double radius, double flux) {
    DiscLight l;
    l.center = center;
    l.normal = normalize(normal);
    l.radius = radius;
    l.flux = flux;
    orthonormal_basis(l.normal, l.u_axis, l.v_axis);
    return l;
  }

  double area() const { return std::numbers::pi * radius * radius; }
  double radiance() const { return flux / (std::numbers::pi * area()); }

  // Uniform point on the disc.
  Vec3 sample_point(double u1, double u2) const {
    double x, y;
    sample_unit_disc(u1, u2, x, y);
    return center + radius * (x * u_axis + y * v_axis);
  }
  // Lambertian emission direction (pdf cos / pi about the normal).
  Vec3 sample_direction(double u1, double u2) const {
    return sample_cosine_hemisphere(normal, u1, u2);
  }
  // Emitted intensity per unit flux towards unit direction w: cos / pi on the front side.
  double emission_kernel(const Vec3& w) const {
    const double c = dot(w, normal);
    return c > 0 ? c / std::numbers::pi : 0;
  }
};

}  // namespace stokeslux
