#include "pipeline/anemometer/anemometer_log.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include "pipeline/anemometer/clock_time.h"
#include "pipeline/core/error.h"

namespace windbob::anemometer {
namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return std::string(s);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    out.push_back(trim(std::string_view(line).substr(start, end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::optional<double> parse_number(std::string s, bool decimal_comma) {
  if (decimal_comma && s.find('.') == std::string::npos) std::replace(s.begin(), s.end(), ',', '.');
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

enum class TimeKind { kSeconds, kClock };

std::optional<TimeKind> time_column_kind(const std::string& name) {
  static const char* const seconds[] = {"time_s",  "t_s",      "time (s)", "time [s]",
                                        "seconds", "time_sec", "elapsed_s"};
  static const char* const clock[] = {"clock",     "time",     "clock_time",
                                      "timestamp", "datetime", "date_time"};
  for (const char* s : seconds)
    if (name == s) return TimeKind::kSeconds;
  for (const char* s : clock)
    if (name == s) return TimeKind::kClock;
  return std::nullopt;
}

// The unit a speed column names, or nullopt when it is not a speed column.
std::optional<std::string> speed_column_unit(const std::string& name) {
  for (const char* prefix : {"wind_speed_", "speed_", "wind_", "velocity_"}) {
    const std::string p(prefix);
    if (name.size() > p.size() && name.compare(0, p.size(), p) == 0) return name.substr(p.size());
  }
  for (auto [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
    const std::size_t a = name.rfind(open);
    if (a != std::string::npos && !name.empty() && name.back() == close &&
        (name.find("speed") != std::string::npos || name.find("wind") != std::string::npos ||
         name.find("velocity") != std::string::npos))
      return trim(name.substr(a + 1, name.size() - a - 2));
  }
  return std::nullopt;
}

struct Problem {
  long line;
  std::string what;
};

}  // namespace

std::optional<double> unit_to_m_s(const std::string& unit) {
  std::string u;
  for (char c : lower(unit))
    if (c != ' ') u += c;
  if (u == "m_s" || u == "m/s" || u == "mps" || u == "ms") return 1.0;
  if (u == "km_h" || u == "km/h" || u == "kmh" || u == "kph") return 1000.0 / 3600.0;
  if (u == "mph" || u == "mi/h" || u == "mi_h") return 0.44704;  // international mile
  if (u == "ft_min" || u == "ft/min" || u == "fpm") return 0.3048 / 60.0;
  if (u == "knots" || u == "knot" || u == "kn" || u == "kt" || u == "kts") return 1852.0 / 3600.0;
  return std::nullopt;
}

AnemometerLog parse_anemometer_csv(const std::string& text, const std::string& path,
                                   const std::optional<std::string>& video_start_clock) {
  AnemometerLog log;
  log.path = path;
  std::istringstream in(text);
  std::string raw;
  long line_no = 0;
  bool have_header = false;
  char sep = ',';
  std::size_t time_col = 0, speed_col = 0, n_cols = 0;
  TimeKind kind = TimeKind::kSeconds;
  double to_m_s = 1;
  std::optional<ClockTime> start;
  std::vector<Problem> problems;

  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (line_no == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // UTF-8 BOM
    const std::string line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = "line " + std::to_string(line_no);

    if (!have_header) {
      have_header = true;
      sep = line.find(',') != std::string::npos    ? ','
            : line.find(';') != std::string::npos  ? ';'
            : line.find('\t') != std::string::npos ? '\t'
                                                   : ',';
      const std::vector<std::string> cols = split(line, sep);
      n_cols = cols.size();
      std::optional<std::size_t> t_idx, s_idx;
      for (std::size_t i = 0; i < cols.size(); ++i) {
        const std::string name = lower(cols[i]);
        if (const auto k = time_column_kind(name)) {
          if (t_idx)
            throw InputError(path, where, "two time columns in the header: '" + line + "'");
          t_idx = i;
          kind = *k;
        } else if (const auto unit = speed_column_unit(name)) {
          const auto factor = unit_to_m_s(*unit);
          if (!factor)
            throw InputError(path, where,
                             "speed column '" + cols[i] + "' has unknown unit '" + *unit +
                                 "' (expected m/s, km/h, mph, ft/min or knots)");
          if (s_idx)
            throw InputError(path, where, "two speed columns in the header: '" + line + "'");
          s_idx = i;
          to_m_s = *factor;
          log.unit = *unit;
        }
      }
      if (!t_idx || !s_idx)
        throw InputError(path, where,
                         "header '" + line +
                             "' needs a time column (time_s or clock) and a speed "
                             "column with its unit (e.g. speed_m_s, speed_km_h)");
      time_col = *t_idx;
      speed_col = *s_idx;
      if (kind == TimeKind::kClock) {
        log.clock_time = true;
        if (!video_start_clock)
          throw InputError(path, where,
                           "the log has clock times, so its run needs video_start_clock in the "
                           "manifest");
        start = parse_clock_time(*video_start_clock);
        if (!start)
          throw InputError(path, "video_start_clock",
                           "'" + *video_start_clock +
                               "' is not a clock time (HH:MM:SS[.fff] or YYYY-MM-DDTHH:MM:SS)");
      }
      continue;
    }

    const std::vector<std::string> f = split(line, sep);
    if (f.size() != n_cols) {
      problems.push_back({line_no, "expected " + std::to_string(n_cols) + " fields, found " +
                                       std::to_string(f.size()) + ": '" + line + "'"});
      continue;
    }
    double t = 0;
    if (kind == TimeKind::kSeconds) {
      const auto v = parse_number(f[time_col], sep == ';');
      if (!v) {
        problems.push_back({line_no, "time '" + f[time_col] + "' is not a number of seconds"});
        continue;
      }
      t = *v;
    } else {
      const auto c = parse_clock_time(f[time_col]);
      if (!c) {
        problems.push_back({line_no, "time '" + f[time_col] +
                                         "' is not a clock time (HH:MM:SS[.fff] or "
                                         "YYYY-MM-DDTHH:MM:SS)"});
        continue;
      }
      t = seconds_between(*start, *c);
    }
    const auto speed = parse_number(f[speed_col], sep == ';');
    if (!speed || *speed < 0) {
      problems.push_back({line_no, "speed '" + f[speed_col] + "' is not a number ≥ 0"});
      continue;
    }
    if (!log.t_s.empty() && t < log.t_s.back()) {
      problems.push_back({line_no, "time goes backwards (" + std::to_string(t) + " s after " +
                                       std::to_string(log.t_s.back()) + " s)"});
      continue;
    }
    log.t_s.push_back(t);
    log.speed_m_s.push_back(*speed * to_m_s);
  }

  if (!have_header) throw InputError(path, "", "empty anemometer log: no header");
  if (!problems.empty()) {
    std::string what = problems.front().what;
    if (problems.size() > 1) {
      what += "; " + std::to_string(problems.size() - 1) + " more bad line(s):";
      for (std::size_t i = 1; i < problems.size() && i <= 10; ++i) {
        what += ' ';  // (two appends: GCC 12 warns falsely on " " + to_string)
        what += std::to_string(problems[i].line);
      }
      if (problems.size() > 11) what += " …";
    }
    throw InputError(path, "line " + std::to_string(problems.front().line), what);
  }
  if (log.t_s.empty()) throw InputError(path, "", "anemometer log has a header but no readings");
  return log;
}

AnemometerLog read_anemometer_log(const std::string& path,
                                  const std::optional<std::string>& video_start_clock) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot open the anemometer log");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_anemometer_csv(ss.str(), path, video_start_clock);
}

}  // namespace windbob::anemometer
