// Dates, local times and time zones into Universal Time (io/civil_time.h), against the
// offsets the zones had: Berlin is UTC+2 in summer and UTC+1 in winter, Denver UTC-6 and
// UTC-7; the hour the clocks skip does not exist.

#include <gtest/gtest.h>

#include "io/civil_time.h"
#include "scene/sun_position.h"

namespace stokeslux {
namespace {

CivilTime at(const char* date, const char* time) {
  CivilTime t;
  parse_date(date, t);
  parse_time(time, t);
  return t;
}

TEST(CivilTime, DatesAndTimesAreReadAndChecked) {
  const CivilTime t = at("2024-02-29", "07:05:30");
  EXPECT_EQ(t.year, 2024);
  EXPECT_EQ(t.month, 2);
  EXPECT_EQ(t.day, 29);
  EXPECT_EQ(t.hour, 7);
  EXPECT_EQ(t.minute, 5);
  EXPECT_EQ(t.second, 30);
  CivilTime u;
  EXPECT_THROW(parse_date("2023-02-29", u), CivilTimeError);  // not a leap year
  EXPECT_THROW(parse_date("1900-02-29", u), CivilTimeError);  // nor is 1900
  EXPECT_NO_THROW(parse_date("2000-02-29", u));               // but 2000 is
  EXPECT_THROW(parse_date("2026-13-01", u), CivilTimeError);
  EXPECT_THROW(parse_date("2026-04-31", u), CivilTimeError);
  EXPECT_THROW(parse_date("21.06.2026", u), CivilTimeError);
  EXPECT_THROW(parse_time("24:00", u), CivilTimeError);
  EXPECT_THROW(parse_time("12:60", u), CivilTimeError);
  EXPECT_THROW(parse_time("noon", u), CivilTimeError);
}

TEST(CivilTime, ZonesGiveTheirOffsetsWithDaylightSavingTime) {
  const double tolerance = 1e-9;  // days
  EXPECT_NEAR(julian_day_in_zone(at("2010-06-15", "11:30"), "Europe/Berlin"),
              julian_day(2010, 6, 15, 9.5), tolerance);
  EXPECT_NEAR(julian_day_in_zone(at("2010-12-15", "10:30"), "Europe/Berlin"),
              julian_day(2010, 12, 15, 9.5), tolerance);
  EXPECT_NEAR(julian_day_in_zone(at("2003-10-17", "12:30:30"), "America/Denver"),
              julian_day(2003, 10, 17, 18.5 + 30.0 / 3600), tolerance);  // MDT, UTC-6
  EXPECT_NEAR(julian_day_at_offset(at("2003-10-17", "12:30:30"), -7),
              julian_day(2003, 10, 17, 19.5 + 30.0 / 3600), tolerance);
  EXPECT_NEAR(julian_day_at_offset(at("2026-01-01", "05:30"), 5.5), julian_day(2026, 1, 1, 0),
              tolerance);
  EXPECT_NEAR(julian_day_in_zone(at("2026-06-21", "12:00"), "UTC"), julian_day(2026, 6, 21, 12),
              tolerance);
  // 29 March 2026: Berlin's clocks go from 02:00 to 03:00.
  EXPECT_THROW(julian_day_in_zone(at("2026-03-29", "02:30"), "Europe/Berlin"), CivilTimeError);
  EXPECT_NO_THROW(julian_day_in_zone(at("2026-03-29", "03:30"), "Europe/Berlin"));
  EXPECT_THROW(julian_day_in_zone(at("2026-06-21", "12:00"), "Europe/Atlantis"), CivilTimeError);
  EXPECT_THROW(julian_day_in_zone(at("2026-06-21", "12:00"), "../zoneinfo/UTC"), CivilTimeError);
  EXPECT_THROW(julian_day_in_zone(at("2026-06-21", "12:00"), ""), CivilTimeError);
}

}  // namespace
}  // namespace stokeslux
