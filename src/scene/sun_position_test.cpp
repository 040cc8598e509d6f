// The sun's position against NREL's Solar Position Algorithm (Reda and Andreas 2004, the
// spa.c reference implementation): the worked example of the SPA paper (Golden, Colorado,
// 17 October 2003, 12:30:30 local standard time, UTC-7), and SPA's output for Auckland,
// Brasilia, Longyearbyen and Singapore in 2010 (1000 hPa, 10 C, delta T 0), within 0.05
// degrees in azimuth and altitude.

#include <gtest/gtest.h>

#include <cmath>

#include "scene/sun_position.h"

namespace stokeslux {
namespace {

struct Reference {
  const char* place;
  int year, month, day;
  double hours_ut, latitude, longitude, azimuth, zenith;
};

TEST(SunPosition, AgreesWithTheSolarPositionAlgorithm) {
  const Reference refs[] = {
      // SPA paper, table A4.1 (topocentric zenith with refraction, azimuth from north).
      {"Golden", 2003, 10, 17, 12.5 + 30.0 / 3600 + 7, 39.742476, -105.1786, 194.34024, 50.11162},
      {"Auckland", 2010, 12, 15, 0.5, -36.840556, 174.74, 346.427128, 13.924050},
      {"Brasilia", 2010, 6, 15, 12.5, -15.793889, -47.882778, 46.250557, 55.629466},
      {"Longyearbyen", 2010, 6, 15, 9.5, 78.22, 15.65, 155.483089, 55.833654},
      {"Singapore", 2010, 3, 15, 6.5, 1.283333, 103.833333, 259.794538, 19.383306},
  };
  for (const Reference& r : refs) {
    const SunAngles s =
        sun_position(julian_day(r.year, r.month, r.day, r.hours_ut), r.latitude, r.longitude);
    // Azimuths compared on the circle.
    const double daz = std::remainder(s.azimuth - r.azimuth, 360.0);
    EXPECT_LT(std::fabs(daz), 0.05) << r.place << ": azimuth " << s.azimuth;
    EXPECT_NEAR(s.altitude, 90 - r.zenith, 0.05) << r.place;
  }
}

TEST(SunPosition, JulianDaysOfMeeus) {
  // Meeus, examples 7.a and 7.b, and the epoch J2000.0.
  EXPECT_DOUBLE_EQ(julian_day(1957, 10, 4, 0.81 * 24), 2436116.31);
  EXPECT_DOUBLE_EQ(julian_day(2000, 1, 1, 12), 2451545.0);
  EXPECT_DOUBLE_EQ(julian_day(1987, 6, 19, 12), 2446966.0);
}

}  // namespace
}  // namespace stokeslux
