#include "scene/sun_position.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stokeslux {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
double wrap360(double a) {
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360 : a;
}
// Terrestrial minus Universal Time, seconds: the polynomial of Espenak and Meeus for
// 2005-2050, extended as it stands elsewhere. An error of a minute here moves the sun by
// a thousandth of a degree along its path.
double delta_t(double year) {
  const double t = year - 2000;
  return 62.92 + 0.32217 * t + 0.005589 * t * t;
}
}  // namespace

double julian_day(int year, int month, int day, double hours) {
  if (month <= 2) {
    year -= 1;
    month += 12;
  }
  const int a = year / 100;
  const int b = 2 - a + a / 4;
  return std::floor(365.25 * (year + 4716)) + std::floor(30.6001 * (month + 1)) + day + b - 1524.5 +
         hours / 24;
}

SunAngles sun_position(double jd_ut, double latitude, double longitude) {
  const double year = 2000 + (jd_ut - 2451545.0) / 365.25;
  const double jde = jd_ut + delta_t(year) / 86400;
  const double T = (jde - 2451545.0) / 36525;  // Julian centuries of TT from J2000.0
  // Eq. 25.2-25.4 and the equation of the centre.
  const double L0 = 280.46646 + T * (36000.76983 + T * 0.0003032);
  const double M = 357.52911 + T * (35999.05029 - T * 0.0001537);
  const double C = (1.914602 - T * (0.004817 + T * 0.000014)) * std::sin(M * kDeg) +
                   (0.019993 - T * 0.000101) * std::sin(2 * M * kDeg) +
                   0.000289 * std::sin(3 * M * kDeg);
  const double omega = 125.04 - 1934.136 * T;
  // The apparent longitude: aberration and the nutation in longitude.
  const double nutation = -0.00478 * std::sin(omega * kDeg);
  const double lambda = L0 + C - 0.00569 + nutation;
  // The true obliquity (eq. 22.2, corrected as in eq. 25.8).
  const double eps0 =
      23.0 + (26.0 + (21.448 - T * (46.8150 + T * (0.00059 - T * 0.001813))) / 60) / 60;
  const double eps = eps0 + 0.00256 * std::cos(omega * kDeg);
  const double sl = std::sin(lambda * kDeg);
  const double ra = std::atan2(std::cos(eps * kDeg) * sl, std::cos(lambda * kDeg)) / kDeg;
  const double dec = std::asin(std::sin(eps * kDeg) * sl);
  // Apparent sidereal time at Greenwich (eq. 12.4, UT), plus the equation of the equinoxes.
  const double Tu = (jd_ut - 2451545.0) / 36525;
  const double gmst = 280.46061837 + 360.98564736629 * (jd_ut - 2451545.0) +
                      Tu * Tu * (0.000387933 - Tu / 38710000);
  const double gast = gmst + nutation * std::cos(eps * kDeg);
  const double H = wrap360(gast + longitude - ra) * kDeg;  // local hour angle
  const double phi = latitude * kDeg;
  const double sin_alt =
      std::sin(phi) * std::sin(dec) + std::cos(phi) * std::cos(dec) * std::cos(H);
  double alt = std::asin(std::clamp(sin_alt, -1.0, 1.0)) / kDeg;
  // Azimuth from north through east (Meeus eq. 13.5 counts from the south).
  const double az =
      std::atan2(-std::cos(dec) * std::sin(H),
                 std::sin(dec) * std::cos(phi) - std::cos(dec) * std::cos(H) * std::sin(phi)) /
      kDeg;
  alt -= 8.794 / 3600 * std::cos(alt * kDeg);  // the parallax of the sun
  // Refraction (SPA eq. 42), while the sun's upper limb is above the horizon.
  constexpr double kPressure = 1010, kTemperature = 10, kHalfSun = 0.26667, kHorizon = 0.5667;
  if (alt >= -(kHalfSun + kHorizon))
    alt += kPressure / 1010 * 283 / (273 + kTemperature) * 1.02 /
           (60 * std::tan((alt + 10.3 / (alt + 5.11)) * kDeg));
  return {wrap360(az), alt};
}

}  // namespace stokeslux
