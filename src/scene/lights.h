#pragma once
// Light sources (MODEL.md section 6 and beyond). Every light has a flux (lumens) and an
// optional polarization state (a normalized Stokes vector in the frame whose reference
// axis is the projection of a world vector `polarization_axis` onto the plane
// perpendicular to the ray: e.g. a luminaire behind a polarizing film).
//   disc, rect   Lambertian emitters on their front side: radiance flux / (pi area), a body
//                that rays can hit (it absorbs unless the light has a material)
//   point        isotropic point source: intensity flux / (4 pi)
//   luminaire    a point source with the goniometric distribution of a photometric file
//                (scene/photometry.h), placed and aimed by a rotation

#include <memory>
#include <numbers>

#include "core/sampling.h"
#include "core/stokes.h"
#include "scene/photometry.h"

namespace stokeslux {

enum class LightKind { disc, rect, point, luminaire };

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

  static Light disc(const Vec3& center, const Vec3& normal, double radius, double flux);
  static Light rect(const Vec3& center, const Vec3& u, const Vec3& v, double flux);
  static Light point(const Vec3& position, double flux);
  // rotation: the luminaire's local x, y, z axes in world coordinates (columns).
  static Light luminaire(const Vec3& position, const Vec3& local_x, const Vec3& local_y,
                         std::shared_ptr<const Photometry> p, double flux);

  bool has_area() const { return kind == LightKind::disc || kind == LightKind::rect; }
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
    return polarization[1] != 0 || polarization[2] != 0 || polarization[3] != 0;
  }
};

}  // namespace stokeslux
