#pragma once
// Where a wind run's wind has settled, found from its angle history: the ball
// hangs still, the blower ramps up, the ball swings out and settles about its
// final angle. The per-run summary averages only after that point, so neither
// the still start nor the ramp leaks into a run's wind.

#include <vector>

#include "pipeline/estimate/window_summary.h"

namespace windbob::estimate {

struct SettleOptions {
  // Span of the trailing mean of θ. About one pendulum period, so that the
  // swing the ramp starts averages out and only the rise of the mean is left.
  double smoothing_s = 1.5;
  // The last part of the run (after the smoothing span) whose median is the
  // final level and whose robust scatter sets the band.
  double final_fraction = 0.3;
  double band_sigmas = 3;           // band = band_sigmas × that scatter, but at least
  double min_band_fraction = 0.02;  // this share of the step from the start to the final level
  double min_band_rad = 2e-4;       // and this (≈ 0.01°)
};

struct Settling {
  double settle_s = 0;  // first time the trailing mean lies within the band; NaN when never
  double final_theta_rad = 0, band_rad = 0;
  double start_theta_rad = 0;  // median over the first smoothing span (the still ball)
};

// From one run's θ per frame (NaN: no ball). NaN settle_s when fewer than a
// handful of angles exist or the mean never reaches the band.
Settling find_settling(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                       const SettleOptions& options = {});

// The summary window of a run: the last `window_s` seconds, never starting
// before `settle_s` (NaN: the run's start). Shorter than window_s when the
// settled part is; `short_window` says so.
struct SummaryWindow {
  TimeWindow window;
  bool short_window = false;
};
SummaryWindow settled_window(double run_begin_s, double run_end_s, double settle_s,
                             double window_s);

// Below this share of frames with an angle, a window's mean rests on too
// little of the window to be taken at face value: the summary marks it.
inline constexpr double kLowCoverage = 0.5;

// Fraction of the frames with t in the window that have a finite value (an
// angle); NaN when no frame lies in it.
double window_coverage(const std::vector<double>& t_s, const std::vector<double>& values,
                       const TimeWindow& window);

}  // namespace windbob::estimate
