#include "io/civil_time.h"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "scene/sun_position.h"

namespace stokeslux {

namespace {

bool leap(int y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int days_in_month(int y, int m) {
  static const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : days[m - 1];
}

// The C library reads a zone from the TZ variable: set it for one conversion, under a lock,
// and put the old value back.
std::mutex tz_mutex;

class ZoneScope {
 public:
  explicit ZoneScope(const std::string& zone) {
    if (const char* old = std::getenv("TZ")) old_ = old;
    setenv("TZ", zone.c_str(), 1);
    tzset();
  }
  ~ZoneScope() {
    if (old_)
      setenv("TZ", old_->c_str(), 1);
    else
      unsetenv("TZ");
    tzset();
  }
  ZoneScope(const ZoneScope&) = delete;
  ZoneScope& operator=(const ZoneScope&) = delete;

 private:
  std::optional<std::string> old_;
};

// Whether the database holds `zone`: a file under TZDIR (or /usr/share/zoneinfo), named by
// letters, digits and + - _ / only (no way out of the folder).
bool zone_exists(const std::string& zone) {
  static const std::regex name("[A-Za-z][A-Za-z0-9_+\\-]*(/[A-Za-z0-9_+\\-]+)*");
  if (!std::regex_match(zone, name)) return false;
  const char* dir = std::getenv("TZDIR");
  const std::filesystem::path file =
      std::filesystem::path(dir && *dir ? dir : "/usr/share/zoneinfo") / zone;
  std::error_code ec;
  return std::filesystem::is_regular_file(file, ec);
}

}  // namespace

void parse_date(const std::string& text, CivilTime& t) {
  static const std::regex form("(-?[0-9]{4})-([0-9]{2})-([0-9]{2})");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw CivilTimeError(fmt::format("'{}' is not a date YYYY-MM-DD", text));
  const int y = std::stoi(m[1]), mo = std::stoi(m[2]), d = std::stoi(m[3]);
  if (y < 1000 || y > 3000)
    throw CivilTimeError(fmt::format("the year {} is outside 1000 to 3000", y));
  if (mo < 1 || mo > 12) throw CivilTimeError(fmt::format("there is no month {}", mo));
  if (d < 1 || d > days_in_month(y, mo))
    throw CivilTimeError(fmt::format("{:04}-{:02} has no day {}", y, mo, d));
  t.year = y;
  t.month = mo;
  t.day = d;
}

void parse_time(const std::string& text, CivilTime& t) {
  static const std::regex form("([0-9]{1,2}):([0-9]{2})(:([0-9]{2}(\\.[0-9]+)?))?");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw CivilTimeError(fmt::format("'{}' is not a time HH:MM or HH:MM:SS", text));
  const int h = std::stoi(m[1]), mi = std::stoi(m[2]);
  const double s = m[4].matched ? std::stod(m[4]) : 0.0;
  if (h > 23 || mi > 59 || s >= 60)
    throw CivilTimeError(fmt::format("{} is not a time of day (00:00 to 23:59:59)", text));
  t.hour = h;
  t.minute = mi;
  t.second = s;
}

double julian_day_at_offset(const CivilTime& t, double hours) {
  const double local = t.hour + t.minute / 60.0 + t.second / 3600;
  return julian_day(t.year, t.month, t.day, local - hours);
}

double julian_day_in_zone(const CivilTime& t, const std::string& zone) {
  if (!zone_exists(zone))
    throw CivilTimeError(
        fmt::format("'{}' is not a time zone of the tz database (e.g. Europe/Berlin, or an "
                    "offset in hours such as 1 or -5)",
                    zone));
  std::lock_guard<std::mutex> lock(tz_mutex);
  const ZoneScope scope(zone);
  std::tm tm{};
  tm.tm_year = t.year - 1900;
  tm.tm_mon = t.month - 1;
  tm.tm_mday = t.day;
  tm.tm_hour = t.hour;
  tm.tm_min = t.minute;
  tm.tm_sec = 0;
  tm.tm_isdst = -1;  // the zone decides
  std::tm asked = tm;
  const std::time_t utc = std::mktime(&tm);
  // A local time the clocks skip comes back normalized to another hour.
  std::tm back{};
  if (utc == static_cast<std::time_t>(-1) || !localtime_r(&utc, &back) ||
      back.tm_hour != asked.tm_hour || back.tm_min != asked.tm_min || back.tm_mday != asked.tm_mday)
    throw CivilTimeError(
        fmt::format("{:04}-{:02}-{:02} {:02}:{:02} does not exist in {} (the "
                    "clocks skip it)",
                    t.year, t.month, t.day, t.hour, t.minute, zone));
  // Unix time 0 is Julian day 2440587.5.
  return 2440587.5 + (static_cast<double>(utc) + t.second) / 86400;
}

}  // namespace stokeslux
