#pragma once
// What a lighting designer checks first about each light: the luminaire report. The flux
// the run uses and what the file declares (lamp lumens, light output ratio, ballast
// factor), the peak intensity and its direction, the beam and field angles (the full
// angles within which the intensity stays above 50 % and 10 % of the plane's peak, in the
// C0-C180 and C90-C270 planes; for area lights the planes through the normal along u and
// v), and the luminous opening. Plus a check that a light's flux can leave it: the share
// of its emission stopped at once, by a surface closer than 1 cm or by the back of a
// one-sided surface (a luminaire above the ceiling).

#include <optional>
#include <string>

#include "scene/scene.h"

namespace stokeslux {

struct LightReport {
  const char* kind = "";  // disc, rect, point, luminaire
  Vec3 position;          // a point-like light's, an area light's centre
  double flux = 0;        // lm, as the run uses it
  double i_max = 0;       // cd, at that flux
  Vec3 i_max_direction;   // world, unit
  // Full angles in degrees, in the two planes (360: every direction of the plane is above
  // the fraction, as for an isotropic source).
  double beam_angle[2] = {0, 0}, field_angle[2] = {0, 0};
  // Luminaires: the file's declarations (empty for the others) and what its table emits.
  // A copy: the report outlives the light it describes (a sanitizer found a test reading
  // a pointer into a destroyed light's table).
  std::optional<PhotometricInfo> file;
  double table_flux = 0;                // lm
  double lor = 0;                       // table flux / (lamp lumens x ballast factor); 0: not known
  double i_max_c = 0, i_max_gamma = 0;  // degrees, the peak's direction in the file's angles
  // Area lights: emitting area (m^2), luminance (cd/m^2), extents (m; disc: the diameter).
  double area = 0, luminance = 0, size_u = 0, size_v = 0;
  // Lights at infinity (sky, sun): no beam. The unobstructed horizontal illuminance (lx),
  // the sky's model, zenith luminance and dop_max, the sun's direct normal illuminance, and
  // the sun's position (degrees; azimuth from north through east) where it is known.
  bool daylight = false;
  std::string model;
  double horizontal_illuminance = 0, zenith_luminance = 0, dop_max = 0, normal_illuminance = 0;
  bool sun_known = false;
  double sun_azimuth = 0, sun_altitude = 0;
};

// Azimuth (from north through east) and altitude in degrees of unit direction d.
void azimuth_altitude(const Vec3& d, const Vec3& north, const Vec3& up, double& azimuth,
                      double& altitude);

LightReport describe_light(const Light& light);
// "disc", "rect", "point" or "luminaire" (the scene file's type), without the report's work.
const char* light_kind_name(LightKind kind);

// The share of light `index`'s flux whose first flight ends within 1 cm or on the back of
// a one-sided, non-transmitting surface, from `samples` emitted rays (deterministic).
double blocked_fraction(const Scene& scene, int index, int samples = 4096);

}  // namespace stokeslux
