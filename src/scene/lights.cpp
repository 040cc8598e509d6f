#include "scene/lights.h"

#include "scene/shapes.h"

namespace stokeslux {

Light Light::disc(const Vec3& center, const Vec3& normal, double radius, double flux) {
  Light l;
  l.kind = LightKind::disc;
  l.center = center;
  l.normal = normalize(normal);
  l.radius = radius;
  l.flux = flux;
  orthonormal_basis(l.normal, l.u_axis, l.v_axis);
  return l;
}

Light Light::rect(const Vec3& center, const Vec3& u, const Vec3& v, double flux) {
  // The same axes as the rectangle that is the light's body.
  const Primitive body = make_rect(center, u, v, -1, true);
  Light l;
  l.kind = LightKind::rect;
  l.center = center;
  l.half_u = body.half_u;
  l.half_v = body.half_v;
  l.u_axis = body.u_axis;
  l.v_axis = body.v_axis;
  l.normal = body.normal;
  l.flux = flux;
  return l;
}

Light Light::point(const Vec3& position, double flux) {
  Light l;
  l.kind = LightKind::point;
  l.center = position;
  l.flux = flux;
  return l;
}

Light Light::luminaire(const Vec3& position, const Vec3& local_x, const Vec3& local_y,
                       std::shared_ptr<const Photometry> p, double flux) {
  Light l;
  l.kind = LightKind::luminaire;
  l.center = position;
  l.u_axis = local_x;
  l.v_axis = local_y;
  l.normal = cross(local_x, local_y);  // local +z (the nadir is -z)
  l.flux = flux;
  l.opening = {p->info.width, p->info.length, p->info.height, p->info.round};
  l.photometry = std::move(p);
  return l;
}

double LuminousOpening::projected_area(const Vec3& d) const {
  const double side = std::sqrt(d.x * d.x + d.y * d.y);
  if (round) return std::numbers::pi / 4 * width * width * std::fabs(d.z) + width * height * side;
  // The faces across local x span width x height, those across y length x height.
  return width * length * std::fabs(d.z) +
         height * (width * std::fabs(d.x) + length * std::fabs(d.y));
}

double Light::area() const {
  switch (kind) {
    case LightKind::disc:
      return std::numbers::pi * radius * radius;
    case LightKind::rect:
      return 4 * half_u * half_v;
    default:
      return 0;
  }
}

Vec3 Light::sample_point(double u1, double u2) const {
  switch (kind) {
    case LightKind::disc: {
      double x, y;
      sample_unit_disc(u1, u2, x, y);
      return center + radius * (x * u_axis + y * v_axis);
    }
    case LightKind::rect:
      return center + (2 * u1 - 1) * half_u * u_axis + (2 * u2 - 1) * half_v * v_axis;
    default:
      return center;
  }
}

Vec3 Light::sample_direction(double u1, double u2, double& weight) const {
  weight = 1;
  switch (kind) {
    case LightKind::disc:
    case LightKind::rect:
      return sample_cosine_hemisphere(normal, u1, u2);
    case LightKind::point: {
      const double z = 1 - 2 * u1, r = std::sqrt(std::max(0.0, 1 - z * z));
      const double phi = 2 * std::numbers::pi * u2;
      return {r * std::cos(phi), r * std::sin(phi), z};
    }
    case LightKind::luminaire: {
      const Vec3 d = photometry->sample(u1, u2, weight);
      return d.x * u_axis + d.y * v_axis + d.z * normal;
    }
  }
  return normal;
}

double Light::emission_kernel(const Vec3& w) const {
  switch (kind) {
    case LightKind::disc:
    case LightKind::rect: {
      const double c = dot(w, normal);
      return c > 0 ? c / std::numbers::pi : 0;
    }
    case LightKind::point:
      return 1 / (4 * std::numbers::pi);
    case LightKind::luminaire: {
      const Vec3 local{dot(w, u_axis), dot(w, v_axis), dot(w, normal)};
      return photometry->intensity(local) / photometry->flux();
    }
  }
  return 0;
}

}  // namespace stokeslux
