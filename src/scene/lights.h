#pragma once
// Light sources (docs/scene-format.md). Every light has a flux (lumens) and an
// optional polarization state (a normalized Stokes vector in the frame whose reference
// axis is the projection of a world vector `polarization_axis` onto the plane
// perpendicular to the ray: e.g. a luminaire behind a polarizing film).
//   disc, rect   Lambertian emitters on their front side: radiance flux / (pi area), a body
//                that rays can hit (it absorbs unless the light has a material)
//   point        isotropic point source: intensity flux / (4 pi)
//   luminaire    a point source with the goniometric distribution of a photometric file
//                (scene/photometry.h), placed and aimed by a rotation
//   sky          a light at infinity: the radiance and polarization of a sky model
//                (scene/sky.h) from every direction above the horizon
//   sun          a light at infinity: a disc of uniform, unpolarized radiance, 0.53 degrees
//                across, giving direct_normal_illuminance on a surface facing it
// Lights at infinity have no position and no flux of their own: Scene::build() gives them
// the flux they send across the disc of the scene's bounding sphere (what a history starting
// from them carries, and what light selection weighs them by).

#include <cmath>
#include <memory>
#include <numbers>

#include "core/sampling.h"
#include "core/stokes.h"
#include "scene/photometry.h"
#include "scene/sky.h"

namespace stokeslux {

enum class LightKind { disc, rect, point, luminaire, sky, sun };

// The sun's disc as seen from the earth: 0.53 degrees across.
constexpr double kSunHalfAngleDegrees = 0.265;

// A point-like light's luminous opening (m), what an observer sees glowing: a rectangle
// `length` along the luminaire's local x (C0-C180) by `width` along local y (C90-C270), or
// a disc of diameter `width` (round), at the bottom (facing the nadir, local -z), with
// luminous sides `height` tall. Its projected area turns intensity into luminance (glare).
struct LuminousOpening {
  double width = 0, length = 0, height = 0;
  bool round = false;
  bool empty() const {
    return round ? !(width > 0) : !(width * length > 0) && !(height * (width + length) > 0);
  }
  // The area seen from local direction d (unit, from the light towards the observer):
  // the bottom's |d_z| share plus the sides'.
  double projected_area(const Vec3& d) const;
};

struct Light {
  LightKind kind = LightKind::disc;
  Vec3 center;                            // position of point-like lights
  Vec3 normal{0, 0, 1};                   // area lights: the emitting side
  Vec3 u_axis{1, 0, 0}, v_axis{0, 1, 0};  // unit; luminaire: local x and y in world
  double radius = 0;                      // disc
  double half_u = 0, half_v = 0;          // rect
  double flux = 0;
  std::shared_ptr<const Photometry> photometry;  // luminaire, scaled to `flux`
  LuminousOpening opening;  // point-like lights: the photometric file's, or the scene's
  StokesVector polarization{1, 0, 0, 0};  // L0 = 1
  Vec3 polarization_axis{1, 0, 0};
  std::shared_ptr<const Sky> sky;  // sky
  // sun: the unit direction towards it, its angular radius's cosine, its radiance
  // (E_n / (pi sin^2 of the angular radius): E_n on a surface facing it), and E_n itself.
  Vec3 sun_direction{0, 0, 1};
  double sun_cos_radius = 1, sun_radiance = 0, normal_illuminance = 0;
  Vec3 up{0, 0, 1};     // lights at infinity: the zenith (nothing comes from below the horizon)
  Vec3 north{0, 1, 0};  // and north (for reports: azimuths count from it through east)

  static Light disc(const Vec3& center, const Vec3& normal, double radius, double flux);
  static Light rect(const Vec3& center, const Vec3& u, const Vec3& v, double flux);
  static Light point(const Vec3& position, double flux);
  // rotation: the luminaire's local x, y, z axes in world coordinates (columns).
  static Light luminaire(const Vec3& position, const Vec3& local_x, const Vec3& local_y,
                         std::shared_ptr<const Photometry> p, double flux);
  static Light sky_light(std::shared_ptr<const Sky> sky);
  // direction: unit, towards the sun; up: the zenith.
  static Light sun_light(const Vec3& direction, double direct_normal_illuminance, const Vec3& up);

  bool has_area() const { return kind == LightKind::disc || kind == LightKind::rect; }
  bool at_infinity() const { return kind == LightKind::sky || kind == LightKind::sun; }
  // A light at a point (point, luminaire): nothing can hit it.
  bool point_like() const { return kind == LightKind::point || kind == LightKind::luminaire; }

  // Lights at infinity. The radiance arriving from unit direction w (towards the light);
  // a direction towards the light and its density per steradian; that density for any w;
  // the integral of the radiance over all directions (cd/m^2 sr: flux per unit area
  // across a plane every direction crosses).
  double radiance_from(const Vec3& w) const;
  Vec3 sample_incoming(double u1, double u2, double& pdf) const;
  double pdf_incoming(const Vec3& w) const;
  double radiance_integral() const;
  // The sun's disc: its solid angle 2 pi (1 - cos r) and the sine of its angular radius r.
  double sun_solid_angle() const { return 2 * std::numbers::pi * (1 - sun_cos_radius); }
  double sun_sin_radius() const { return std::sqrt(1 - sun_cos_radius * sun_cos_radius); }
  // The unobstructed illuminance on a horizontal surface (the plane normal to `up`).
  double horizontal_illuminance() const;
  double area() const;
  double radiance() const { return flux / (std::numbers::pi * area()); }

  // A uniform point on an area light; the position of a point-like one.
  Vec3 sample_point(double u1, double u2) const;
  // An emission direction and the weight (emitted flux per history / flux) it carries:
  // 1 except for luminaires, whose sampling table is coarser than their interpolation.
  Vec3 sample_direction(double u1, double u2, double& weight) const;
  // Emitted intensity per unit flux towards unit direction w (from the sampled point for
  // area lights): cos / pi, 1 / (4 pi), or I(w) / flux.
  double emission_kernel(const Vec3& w) const;
  // The light's Stokes vector for emitted intensity (or radiance) `amount` along w.
  Stokes emitted(const Vec3& w, double amount) const {
    if (kind == LightKind::sky) return sky->stokes(-w, amount);
    Stokes s{polarization, make_frame(w, polarization_axis)};
    for (double& x : s.L)
      x *= amount;
    return s;
  }
  // Point-like lights: world direction w in the light's local frame (luminaire: x = u_axis,
  // y = v_axis, z = normal; a point light: world axes).
  Vec3 to_local(const Vec3& w) const {
    if (kind != LightKind::luminaire) return w;
    return {dot(w, u_axis), dot(w, v_axis), dot(w, normal)};
  }
  bool polarized() const {
    if (kind == LightKind::sky) return sky->settings().dop_max > 0 && sky->settings().sun;
    return polarization[1] != 0 || polarization[2] != 0 || polarization[3] != 0;
  }
};

}  // namespace stokeslux
