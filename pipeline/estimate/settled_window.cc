#include "pipeline/estimate/settled_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/core/median.h"
#include "pipeline/estimate/still_noise.h"

namespace windbob::estimate {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Settling find_settling(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                       const SettleOptions& o) {
  if (t_s.size() != theta_rad.size())
    throw std::invalid_argument("find_settling: times and angles differ in length");
  if (!(o.smoothing_s > 0) || !(o.final_fraction > 0 && o.final_fraction < 1))
    throw std::invalid_argument("find_settling: smoothing_s must be > 0, final_fraction in (0, 1)");
  Settling s;
  s.settle_s = s.final_theta_rad = s.band_rad = s.start_theta_rad = kNaN;
  const std::size_t n = t_s.size();
  if (n < 5) return s;

  // Trailing mean over [t − smoothing_s, t] of the finite angles, by prefix
  // sums; defined only once a whole span lies inside the run, and only where
  // at least half of the span's frames have an angle.
  std::vector<double> sum(n + 1, 0.0), count(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const bool ok = std::isfinite(theta_rad[k]);
    sum[k + 1] = sum[k] + (ok ? theta_rad[k] : 0.0);
    count[k + 1] = count[k] + (ok ? 1.0 : 0.0);
  }
  std::vector<double> smooth(n, kNaN);
  std::size_t lo = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (t_s[lo] < t_s[k] - o.smoothing_s) ++lo;
    if (t_s[k] - t_s.front() < o.smoothing_s) continue;
    const double frames = static_cast<double>(k - lo + 1), seen = count[k + 1] - count[lo];
    if (seen >= 0.5 * frames && seen > 0) smooth[k] = (sum[k + 1] - sum[lo]) / seen;
  }

  std::vector<double> start;
  for (std::size_t k = 0; k < n && t_s[k] - t_s.front() <= o.smoothing_s; ++k)
    if (std::isfinite(theta_rad[k])) start.push_back(theta_rad[k]);
  if (!start.empty()) s.start_theta_rad = median(start);

  const double t_final = t_s.back() - o.final_fraction * (t_s.back() - t_s.front());
  std::vector<double> tail;
  for (std::size_t k = 0; k < n; ++k)
    if (t_s[k] >= t_final && std::isfinite(smooth[k])) tail.push_back(smooth[k]);
  if (tail.size() < 5) return s;
  s.final_theta_rad = median(tail);
  const double step =
      std::isfinite(s.start_theta_rad) ? std::abs(s.final_theta_rad - s.start_theta_rad) : 0.0;
  s.band_rad =
      std::max({o.band_sigmas * robust_sigma(tail), o.min_band_fraction * step, o.min_band_rad});
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(smooth[k]) && std::abs(smooth[k] - s.final_theta_rad) <= s.band_rad) {
      s.settle_s = t_s[k];
      break;
    }
  return s;
}

SummaryWindow settled_window(double run_begin_s, double run_end_s, double settle_s,
                             double window_s) {
  if (!(window_s > 0)) throw std::invalid_argument("summary window must be > 0 s");
  const double begin = std::isfinite(settle_s) ? std::max(run_begin_s, settle_s) : run_begin_s;
  SummaryWindow w;
  w.window.end_s = run_end_s;
  w.window.begin_s = std::max(begin, run_end_s - window_s);
  w.short_window = w.window.end_s - w.window.begin_s < window_s - 1e-9;
  return w;
}

double window_coverage(const std::vector<double>& t_s, const std::vector<double>& values,
                       const TimeWindow& w) {
  if (t_s.size() != values.size())
    throw std::invalid_argument("window_coverage: times and values differ in length");
  std::size_t frames = 0, seen = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k)
    if (t_s[k] >= w.begin_s && t_s[k] <= w.end_s) {
      ++frames;
      seen += std::isfinite(values[k]) ? 1 : 0;
    }
  return frames == 0 ? kNaN : static_cast<double>(seen) / static_cast<double>(frames);
}

}  // namespace windbob::estimate
