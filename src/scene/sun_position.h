#pragma once
// The sun's apparent position from a place and a moment (Universal Time), by the
// low-precision solar coordinates of J. Meeus, "Astronomical Algorithms" (2nd ed., 1998),
// chapter 25 (the sun's apparent longitude to 0.01 degree), his mean sidereal time
// (eq. 12.4) corrected for nutation, the horizontal coordinates of chapter 13, the
// parallax of the sun (8.794"), and the atmospheric refraction of NREL's SPA (Reda and
// Andreas 2004, eq. 42) at 1010 hPa and 10 C. Good to about 0.01 degree between 1900 and
// 2100 (checked against SPA's own output in sun_position_test.cpp).

namespace stokeslux {

struct SunAngles {
  double azimuth = 0;   // degrees from north towards east (90 = east, 180 = south)
  double altitude = 0;  // apparent elevation above the horizon, degrees (refraction included)
};

// The Julian day of a moment of the proleptic Gregorian calendar (Meeus eq. 7.1).
double julian_day(int year, int month, int day, double hours);

// latitude: degrees north; longitude: degrees east (west negative); jd_ut: Julian day (UT).
SunAngles sun_position(double jd_ut, double latitude, double longitude);

}  // namespace stokeslux
