#include "pipeline/anemometer/clock_time.h"

#include <charconv>
#include <cmath>
#include <string>

namespace windbob::anemometer {
namespace {

bool parse_int(std::string_view s, int digits, int* out) {
  if (static_cast<int>(s.size()) != digits) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm).
long days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const int era = (y >= 0 ? y : y - 399) / 400;
  const int yoe = y - era * 400;
  const int doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return static_cast<long>(era) * 146097 + doe - 719468;
}

std::optional<double> parse_hms(std::string_view s) {
  // HH:MM:SS with an optional fraction.
  if (s.size() < 8 || s[2] != ':' || s[5] != ':') return std::nullopt;
  int h = 0, m = 0, sec = 0;
  if (!parse_int(s.substr(0, 2), 2, &h) || !parse_int(s.substr(3, 2), 2, &m) ||
      !parse_int(s.substr(6, 2), 2, &sec))
    return std::nullopt;
  double frac = 0;
  if (s.size() > 8) {
    if (s[8] != '.' && s[8] != ',') return std::nullopt;
    const std::string_view f = s.substr(9);
    if (f.empty()) return std::nullopt;
    for (char c : f)
      if (c < '0' || c > '9') return std::nullopt;
    frac = std::stod("0." + std::string(f));
  }
  if (h > 23 || m > 59 || sec > 60) return std::nullopt;
  return h * 3600.0 + m * 60.0 + sec + frac;
}

}  // namespace

std::optional<ClockTime> parse_clock_time(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (!s.empty() && s.back() == 'Z') s.remove_suffix(1);
  ClockTime out;
  if (s.size() >= 10 && s[4] == '-' && s[7] == '-') {
    int y = 0, mo = 0, d = 0;
    if (!parse_int(s.substr(0, 4), 4, &y) || !parse_int(s.substr(5, 2), 2, &mo) ||
        !parse_int(s.substr(8, 2), 2, &d) || mo < 1 || mo > 12 || d < 1 || d > 31)
      return std::nullopt;
    if (s.size() < 11 || (s[10] != 'T' && s[10] != ' ')) return std::nullopt;
    out.day = days_from_civil(y, mo, d);
    s.remove_prefix(11);
  }
  const auto hms = parse_hms(s);
  if (!hms) return std::nullopt;
  out.seconds_of_day = *hms;
  return out;
}

double seconds_between(const ClockTime& start, const ClockTime& t) {
  if (start.day && t.day)
    return static_cast<double>(*t.day - *start.day) * 86400.0 + t.seconds_of_day -
           start.seconds_of_day;
  double d = t.seconds_of_day - start.seconds_of_day;
  if (d > 43200) d -= 86400;
  if (d < -43200) d += 86400;
  return d;
}

}  // namespace windbob::anemometer
