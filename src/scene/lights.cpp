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

Light Light::sky_light(std::shared_ptr<const Sky> sky) {
  Light l;
  l.kind = LightKind::sky;
  l.up = sky->settings().up;
  l.sky = std::move(sky);
  return l;
}

Light Light::sun_light(const Vec3& direction, double direct_normal_illuminance, const Vec3& up) {
  Light l;
  l.kind = LightKind::sun;
  l.sun_direction = normalize(direction);
  l.up = normalize(up);
  const double radius = kSunHalfAngleDegrees * std::numbers::pi / 180;
  l.sun_cos_radius = std::cos(radius);
  l.normal_illuminance = direct_normal_illuminance;
  // E_n = L times the disc's projected solid angle seen face on, pi sin^2(radius).
  l.sun_radiance =
      direct_normal_illuminance / (std::numbers::pi * std::sin(radius) * std::sin(radius));
  orthonormal_basis(l.sun_direction, l.u_axis, l.v_axis);
  return l;
}

double Light::radiance_from(const Vec3& w) const {
  if (!(dot(w, up) > 0)) return 0;  // below the horizon: the earth
  if (kind == LightKind::sky) return sky->radiance(w);
  return dot(w, sun_direction) >= sun_cos_radius ? sun_radiance : 0;
}

Vec3 Light::sample_incoming(double u1, double u2, double& pdf) const {
  if (kind == LightKind::sky) return sky->sample(u1, u2, pdf);
  // Uniform over the sun's cone of solid angle 2 pi (1 - cos radius).
  const double z = 1 - u1 * (1 - sun_cos_radius), r = std::sqrt(std::max(0.0, 1 - z * z));
  const double phi = 2 * std::numbers::pi * u2;
  pdf = 1 / sun_solid_angle();
  return r * std::cos(phi) * u_axis + r * std::sin(phi) * v_axis + z * sun_direction;
}

double Light::pdf_incoming(const Vec3& w) const {
  if (kind == LightKind::sky) return sky->pdf(w);
  return dot(w, sun_direction) >= sun_cos_radius ? 1 / sun_solid_angle() : 0;
}

double Light::radiance_integral() const {
  if (kind == LightKind::sky) return sky->settings().zenith_luminance * sky->relative_integral();
  // A sun wholly below the horizon sends nothing (and is never chosen); one partly set is
  // sampled whole, its directions below the horizon weighing nothing.
  if (dot(sun_direction, up) <= -sun_sin_radius()) return 0;
  return sun_radiance * sun_solid_angle();
}

double Light::horizontal_illuminance() const {
  if (kind == LightKind::sky) return sky->horizontal_illuminance();
  // The disc's projected solid angle on the horizontal is pi sin^2(radius) sin(altitude)
  // while all of it is above the horizon; a sun partly set is integrated numerically.
  const double s = dot(sun_direction, up);
  const double sin_r = sun_sin_radius();
  if (s >= sin_r) return normal_illuminance * s;
  if (s <= -sin_r) return 0;
  double sum = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double pdf;
      const Vec3 w = sample_incoming((i + 0.5) / n, (j + 0.5) / n, pdf);
      sum += radiance_from(w) * std::max(0.0, dot(w, up)) / pdf;
    }
  return sum / (n * n);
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
    case LightKind::sky:
    case LightKind::sun: {
      // Lights at infinity: the direction of travel, weighted by radiance / (pdf x integral)
      // (1 where the sampling follows the radiance exactly).
      double pdf;
      const Vec3 w = sample_incoming(u1, u2, pdf);
      const double total = radiance_integral();
      weight = pdf > 0 && total > 0 ? radiance_from(w) / (pdf * total) : 0;
      return -w;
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
    case LightKind::sky:
    case LightKind::sun:
      return 0;  // no point emits towards a detector: a light at infinity is a direction
  }
  return 0;
}

}  // namespace stokeslux
