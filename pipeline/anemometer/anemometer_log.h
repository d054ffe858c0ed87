#pragma once
// Handheld anemometer logs: CSV with a header naming a time column and a speed
// column whose unit is in its name. Every line that is not a reading (bad
// number, missing field, negative speed, time going backwards) is an error
// naming the file and line; nothing is silently dropped or guessed. Blank lines
// and lines starting with '#' are allowed.
//
// Time column: `time_s` (also `t_s`, `time (s)`, `seconds`) — seconds from the
// video's first frame; or `clock` (also `time`, `clock_time`, `timestamp`,
// `datetime`) — wall-clock time, needing the run's video_start_clock.
// Speed column: `speed_<unit>`, `wind_<unit>`, `<name> (<unit>)` or
// `<name> [<unit>]`, unit one of m/s (m_s, mps), km/h (km_h, kmh, kph),
// mph, ft/min (ft_min, fpm), knots (kn, kt, kts). Other columns are ignored;
// two speed columns are an error. Separator: ',', ';' or tab, from the header.

#include <optional>
#include <string>
#include <vector>

namespace windbob::anemometer {

struct AnemometerLog {
  std::string path;
  std::string unit;         // as the header spelled it, e.g. "km/h"
  bool clock_time = false;  // the log's times were wall-clock times
  std::vector<double> t_s;  // seconds from the video's first frame
  std::vector<double> speed_m_s;
};

// m/s per one of `unit`, nullopt when the unit is not known.
std::optional<double> unit_to_m_s(const std::string& unit);

// `path` names the source in errors. Throws windbob::InputError.
AnemometerLog parse_anemometer_csv(const std::string& text, const std::string& path,
                                   const std::optional<std::string>& video_start_clock);
AnemometerLog read_anemometer_log(const std::string& path,
                                  const std::optional<std::string>& video_start_clock);

}  // namespace windbob::anemometer
