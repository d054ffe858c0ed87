#pragma once
// Wall-clock times as handheld meters log them and manifests give them:
// "HH:MM:SS[.fff]" or "YYYY-MM-DD[T ]HH:MM:SS[.fff][Z]".

#include <optional>
#include <string_view>

namespace windbob::anemometer {

struct ClockTime {
  std::optional<long> day;  // days since 1970-01-01 when a date was given
  double seconds_of_day = 0;
};

// nullopt when `text` is not one of the forms above (or out of range).
std::optional<ClockTime> parse_clock_time(std::string_view text);

// Seconds from `start` to `t`. With both dates, the true difference; otherwise
// by time of day, taking the nearer of same-day and across-midnight.
double seconds_between(const ClockTime& start, const ClockTime& t);

}  // namespace windbob::anemometer
