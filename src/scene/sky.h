#pragma once
// The sky as a light at infinity: its luminance distribution, its polarization and its
// importance sampling. Directions w are unit world vectors pointing towards the sky (the
// light travels along -w); `up` is the zenith. Below the horizon the sky gives nothing
// (the ground is scene geometry, or absent).
//
// Luminance models (L_z the zenith luminance, Z the zenith angle of w, chi its angle from
// the sun, Z_s the sun's zenith angle):
//   uniform       L = L_z
//   cie_overcast  L = L_z (1 + 2 cos Z) / 3 (Moon and Spencer 1942, the traditional CIE
//                 overcast sky)
//   cie_general   L = L_z f(chi) phi(Z) / (f(Z_s) phi(0)), the 15 standard general skies
//                 of ISO 15469:2004 / CIE S 011/E:2003, with the gradation
//                 phi(Z) = 1 + a exp(b / cos Z) (phi = 1 at the horizon) and the
//                 indicatrix f(chi) = 1 + c (exp(d chi) - exp(d pi / 2)) + e cos^2 chi.
// Polarization (single Rayleigh scattering): the degree of linear polarization at angle
// gamma from the sun is dop_max sin^2 gamma / (1 + cos^2 gamma), with the electric field
// perpendicular to the plane through the sun, the sky element and the observer; it needs
// the sun's position. dop_max = 0 is an unpolarized sky.

#include <memory>
#include <optional>

#include "core/distribution2d.h"
#include "core/stokes.h"

namespace stokeslux {

enum class SkyModel { uniform, cie_overcast, cie_general };

struct SkySettings {
  SkyModel model = SkyModel::uniform;
  int cie_type = 0;             // 1 .. 15 for cie_general
  std::optional<Vec3> sun;      // unit direction towards the sun
  double zenith_luminance = 0;  // cd/m^2
  double dop_max = 0;           // Rayleigh's degree at 90 degrees from the sun
  Vec3 up{0, 0, 1};
};

// The gradation and indicatrix parameters of standard general sky `type` (1 .. 15).
struct CieSkyParameters {
  double a, b, c, d, e;
};
CieSkyParameters cie_sky_parameters(int type);

class Sky {
 public:
  explicit Sky(const SkySettings& s);
  const SkySettings& settings() const { return s_; }

  // L(w) / L_z, 0 below the horizon.
  double relative_luminance(const Vec3& w) const;
  double radiance(const Vec3& w) const { return s_.zenith_luminance * relative_luminance(w); }
  // Rayleigh's degree of linear polarization at w (0 without a sun or with dop_max 0).
  double degree_of_polarization(const Vec3& w) const;
  // The light arriving from w with radiance `amount`, travelling along -w: S1 > 0 along
  // the reference axis sun x w (perpendicular to the scattering plane), S2 = S3 = 0.
  Stokes stokes(const Vec3& w, double amount) const;

  // Integrals over the upper hemisphere, per unit zenith luminance, by quadrature:
  // integral of L / L_z dw (the flux per unit area across a plane the light crosses
  // along every direction) and of L / L_z cos Z dw (horizontal illuminance / L_z).
  double relative_integral() const { return shape_->integral; }
  double relative_horizontal_illuminance() const { return shape_->horizontal; }
  double horizontal_illuminance() const { return s_.zenith_luminance * shape_->horizontal; }

  // A direction towards the sky drawn from a table of the luminance (equal solid-angle
  // cells), and its density per steradian; pdf(w) for any w (0 below the horizon).
  Vec3 sample(double u1, double u2, double& pdf) const;
  double pdf(const Vec3& w) const;
  // Whether the two share their sampling table (skies of one shape do: see Shape below).
  bool shares_table_with(const Sky& o) const { return shape_ == o.shape_; }

 private:
  Vec3 direction(double x, double y) const;  // cell coordinates -> w
  SkySettings s_;
  Vec3 east_, north_;  // a basis of the horizon: the table's azimuth 0 is east_
  CieSkyParameters p_{};
  double norm_ = 1;  // f(Z_s) phi(0) for cie_general
  // What depends on the sky's shape alone (model, type, sun, up), not on its luminance:
  // shared by every Sky of that shape alive (a table is 0.5 MB and 20 ms to make; a scene
  // of 2,000 skies, or a sky read twice to scale it, makes it once).
  struct Shape {
    Distribution2D table;
    double integral = 0, horizontal = 0;
  };
  std::shared_ptr<const Shape> shape_;
  std::shared_ptr<const Shape> make_shape() const;
};

}  // namespace stokeslux
