#pragma once
// Anemometer logs as a handheld meter exports them (README "## windbob-synth"):
// CSV, a one-line header naming the time column and the speed with its unit, one
// reading per second, each the mean speed of the preceding second with a few
// percent of noise, rounded to the meter's display resolution.
//
//   time_s,speed_m_s          seconds since the video's first frame
//   1.37,0.00
//   2.37,0.00 ...
//
// Speed columns: speed_m_s (2 decimals), speed_km_h (1), speed_mph (1),
// speed_ft_min (0), speed_knots (1). With clock times the first column is
// `clock` and holds local ISO-8601 times, "2026-03-14T10:00:05", aligned to the
// manifest's video_start_clock of the run.

#include <cstdint>
#include <string>
#include <vector>

namespace windbob::synth {

struct AnemometerUnit {
  std::string name;    // m/s, km/h, mph, ft/min, knots
  std::string column;  // speed_m_s, speed_km_h, ...
  double per_m_s;      // value in this unit of 1 m/s
  int decimals;
};
// Throws std::invalid_argument for an unknown unit.
const AnemometerUnit& anemometer_unit(const std::string& name);

struct AnemometerReading {
  double t_s;        // since the video's first frame (true time)
  double speed_m_s;  // the reading in m/s, before rounding to the display
};

struct AnemometerLogSpec {
  std::string unit = "m/s";
  bool clock = false;
  std::string video_start_clock;  // "YYYY-MM-DDTHH:MM:SS[.fff]" (needed with clock)
};

// Writes atomically (temporary file, then rename).
void write_anemometer_log(const std::string& path, const AnemometerLogSpec& spec,
                          const std::vector<AnemometerReading>& readings);

// Clock helpers (local time without zone, as a meter shows it). Seconds since
// 1970-01-01T00:00:00 of an ISO time, and back (`decimals` fractional digits).
double iso_clock_to_s(const std::string& iso);  // throws std::invalid_argument
std::string s_to_iso_clock(double seconds, int decimals);

}  // namespace windbob::synth
