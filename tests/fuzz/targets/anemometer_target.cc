// The anemometer log parser on arbitrary text.

#include <cmath>
#include <optional>
#include <stdexcept>

#include "pipeline/anemometer/anemometer_log.h"
#include "pipeline/anemometer/clock_time.h"
#include "pipeline/core/error.h"
#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {

FuzzOutcome fuzz_anemometer_log(std::string_view text) {
  const std::string file = "fuzz-anemometer.csv";
  std::optional<std::string> start;
  constexpr std::string_view kStart = "#start=";
  if (text.substr(0, kStart.size()) == kStart) {
    const size_t end = text.find('\n');
    start = std::string(
        text.substr(kStart.size(), end == std::string_view::npos ? end : end - kStart.size()));
    anemometer::parse_clock_time(*start);
  }
  try {
    const anemometer::AnemometerLog log =
        anemometer::parse_anemometer_csv(std::string(text), file, start);
    // What the header promises of an accepted log.
    if (log.t_s.size() != log.speed_m_s.size())
      throw std::logic_error("times and speeds differ in number");
    for (size_t i = 0; i < log.t_s.size(); ++i) {
      if (!std::isfinite(log.t_s[i]) || !std::isfinite(log.speed_m_s[i]) || log.speed_m_s[i] < 0)
        throw std::logic_error(
            "accepted a reading that is not a finite speed >= 0 at a finite time");
      if (i > 0 && log.t_s[i] < log.t_s[i - 1])
        throw std::logic_error("accepted a time going backwards");
    }
    return {true, ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  }
}

}  // namespace windbob::fuzz
