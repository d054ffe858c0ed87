#include "pipeline/estimate/window_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace windbob::estimate {

TimeWindow last_window(double run_begin_s, double run_end_s, double window_s) {
  if (!(window_s > 0)) throw std::invalid_argument("summary window must be > 0 s");
  const double length = run_end_s - run_begin_s;
  if (!(length >= window_s - 1e-9)) {
    throw WindowTooShort(
        fmt::format("run lasts {:.2f} s, shorter than the {:.2f} s summary window; no summary "
                    "(shorten the window with --window-s)",
                    length, window_s));
  }
  return {run_end_s - window_s, run_end_s};
}

WindowStats window_stats(const std::vector<double>& t_s, const std::vector<double>& values,
                         const TimeWindow& w) {
  if (t_s.size() != values.size())
    throw std::invalid_argument("window_stats: times and values differ in length");
  // Two passes (mean, then squared deviations) for accuracy.
  WindowStats s;
  double sum = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k)
    if (t_s[k] >= w.begin_s && t_s[k] <= w.end_s && std::isfinite(values[k])) {
      sum += values[k];
      ++s.n;
    }
  if (s.n == 0) {
    s.mean = s.std = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean = sum / static_cast<double>(s.n);
  double ss = 0;
  for (std::size_t k = 0; k < t_s.size(); ++k)
    if (t_s[k] >= w.begin_s && t_s[k] <= w.end_s && std::isfinite(values[k]))
      ss += (values[k] - s.mean) * (values[k] - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / static_cast<double>(s.n - 1)) : 0.0;
  return s;
}

double batch_mean_sigma(const std::vector<double>& t_s, const std::vector<double>& values,
                        const TimeWindow& w, int batches) {
  if (t_s.size() != values.size())
    throw std::invalid_argument("batch_mean_sigma: times and values differ in length");
  if (batches < 2) throw std::invalid_argument("batch_mean_sigma: need at least 2 batches");
  std::vector<double> v;
  for (std::size_t k = 0; k < t_s.size(); ++k)
    if (t_s[k] >= w.begin_s && t_s[k] <= w.end_s && std::isfinite(values[k]))
      v.push_back(values[k]);
  const std::size_t n = v.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t b = std::min<std::size_t>(static_cast<std::size_t>(batches), n / 2);
  if (b < 2) {
    const WindowStats s = window_stats(t_s, values, w);
    return s.std / std::sqrt(static_cast<double>(s.n));
  }
  std::vector<double> means(b, 0.0);
  for (std::size_t i = 0; i < b; ++i) {
    const std::size_t lo = i * n / b, hi = (i + 1) * n / b;
    for (std::size_t k = lo; k < hi; ++k) means[i] += v[k];
    means[i] /= static_cast<double>(hi - lo);
  }
  double mean = 0;
  for (double m : means) mean += m / static_cast<double>(b);
  double ss = 0;
  for (double m : means) ss += (m - mean) * (m - mean);
  return std::sqrt(ss / static_cast<double>(b - 1) / static_cast<double>(b));
}

}  // namespace windbob::estimate
