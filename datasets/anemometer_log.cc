#include "datasets/anemometer_log.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace windbob::synth {

const AnemometerUnit& anemometer_unit(const std::string& name) {
  static const std::vector<AnemometerUnit> units = {
      {"m/s", "speed_m_s", 1.0, 2},
      {"km/h", "speed_km_h", 3.6, 1},
      {"mph", "speed_mph", 3600.0 / 1609.344, 1},
      {"ft/min", "speed_ft_min", 60.0 / 0.3048, 0},
      {"knots", "speed_knots", 3600.0 / 1852.0, 1},
  };
  for (const auto& u : units)
    if (u.name == name) return u;
  throw std::invalid_argument("unknown anemometer unit '" + name +
                              "' (known: m/s, km/h, mph, ft/min, knots)");
}

double iso_clock_to_s(const std::string& iso) {
  int Y, M, D, h, m;
  double s;
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%lf", &Y, &M, &D, &h, &m, &s) != 6)
    throw std::invalid_argument("not an ISO-8601 local time: '" + iso + "'");
  std::tm tm{};
  tm.tm_year = Y - 1900;
  tm.tm_mon = M - 1;
  tm.tm_mday = D;
  tm.tm_hour = h;
  tm.tm_min = m;
  tm.tm_sec = 0;
  return static_cast<double>(timegm(&tm)) + s;
}

std::string s_to_iso_clock(double seconds, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double rounded = std::round(seconds * scale) / scale;
  const std::time_t whole = static_cast<std::time_t>(std::floor(rounded));
  std::tm tm{};
  gmtime_r(&whole, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  std::string out = buf;
  if (decimals > 0) {
    out += fmt::format("{:.{}f}", rounded - std::floor(rounded), decimals).substr(1);  // ".250"
  }
  return out;
}

void write_anemometer_log(const std::string& path, const AnemometerLogSpec& spec,
                          const std::vector<AnemometerReading>& readings) {
  const AnemometerUnit& unit = anemometer_unit(spec.unit);
  const double start = spec.clock ? iso_clock_to_s(spec.video_start_clock) : 0.0;
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f << (spec.clock ? "clock" : "time_s") << ',' << unit.column << '\n';
    for (const AnemometerReading& r : readings) {
      if (spec.clock) {
        f << s_to_iso_clock(start + r.t_s, 0);
      } else {
        f << fmt::format("{:.2f}", r.t_s);
      }
      f << fmt::format(",{:.{}f}\n", r.speed_m_s * unit.per_m_s, unit.decimals);
    }
    if (!f.flush()) throw std::runtime_error(path + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace windbob::synth
