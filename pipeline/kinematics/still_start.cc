#include "pipeline/kinematics/still_start.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/median.h"

namespace windbob::kinematics {

std::optional<StillStart> find_still_start(const std::vector<BallSample>& samples,
                                           const StillOptions& options) {
  size_t first = 0;
  while (first < samples.size() && !samples[first].seen) ++first;
  if (first == samples.size()) return std::nullopt;
  const double t0 = samples[first].t_s;

  // Seed: the first seed_window_s of seen samples; its median is the start point
  // and its median absolute deviation the detection noise.
  std::vector<double> xs, ys;
  for (size_t k = first; k < samples.size() && samples[k].t_s < t0 + options.seed_window_s; ++k)
    if (samples[k].seen) xs.push_back(samples[k].x_px), ys.push_back(samples[k].y_px);
  if (xs.size() < 3) return std::nullopt;
  const double mx = median(xs), my = median(ys);
  std::vector<double> dev;
  for (size_t i = 0; i < xs.size(); ++i) dev.push_back(std::hypot(xs[i] - mx, ys[i] - my));
  const double noise = 1.4826 * median(dev);
  if (noise > options.max_noise_px) return std::nullopt;
  const double tol = std::max(options.min_tolerance_px, options.noise_multiple * noise);

  // Grow while the ball stays within the tolerance; unseen frames do not end it.
  size_t end = first;
  for (size_t k = first; k < samples.size(); ++k) {
    if (!samples[k].seen) continue;
    if (std::hypot(samples[k].x_px - mx, samples[k].y_px - my) > tol) break;
    end = k + 1;
  }
  const double t_leave = end < samples.size() ? samples[end].t_s : samples.back().t_s;
  const double t_stop = end < samples.size() ? t_leave - options.trim_end_s : t_leave + 1;
  StillStart s;
  s.begin = first;
  double sx = 0, sy = 0, sr = 0;
  int n = 0;
  for (size_t k = first; k < end && samples[k].t_s < t_stop; ++k) {
    if (!samples[k].seen) continue;
    sx += samples[k].x_px, sy += samples[k].y_px, sr += samples[k].radius_px;
    ++n;
    s.end = k + 1;
  }
  if (n < 3) return std::nullopt;
  s.x_px = sx / n, s.y_px = sy / n, s.radius_px = sr / n;
  s.duration_s = samples[s.end - 1].t_s - samples[s.begin].t_s;
  if (s.duration_s < options.min_still_s) return std::nullopt;
  double ss = 0;
  for (size_t k = s.begin; k < s.end; ++k)
    if (samples[k].seen)
      ss += std::pow(samples[k].x_px - s.x_px, 2) + std::pow(samples[k].y_px - s.y_px, 2);
  s.noise_px = std::sqrt(ss / n);
  return s;
}

}  // namespace windbob::kinematics
