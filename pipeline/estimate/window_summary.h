#pragma once
// What windbob-summarize reports per run and method: mean and standard
// deviation over the last `window_s` seconds of the run, the same window for
// the anemometer. A run shorter than its window gives an error saying so, never
// a number from a shorter stretch.

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace windbob::estimate {

// The run is too short for the requested window (the message says by how much).
class WindowTooShort : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TimeWindow {
  double begin_s = 0, end_s = 0;  // inclusive
};

// [run_end − window, run_end]; throws WindowTooShort when the run lasts less
// than window_s (run_end − run_begin < window_s) or std::invalid_argument when
// window_s ≤ 0.
TimeWindow last_window(double run_begin_s, double run_end_s, double window_s);

struct WindowStats {
  double mean = 0;
  double std = 0;     // sample standard deviation (n − 1); 0 when n = 1
  std::size_t n = 0;  // finite values inside the window
};

// Over the finite values with t in the window. n = 0 gives NaN mean and std.
WindowStats window_stats(const std::vector<double>& t_s, const std::vector<double>& values,
                         const TimeWindow& window);

// Standard uncertainty of the window mean when successive values are
// correlated (a filter's estimates are, over many frames): the finite values in
// the window are cut into `batches` contiguous batches and the spread of the
// batch means, over √batches, is returned. With fewer than two values per
// batch: the plain std/√n; NaN with fewer than two values.
double batch_mean_sigma(const std::vector<double>& t_s, const std::vector<double>& values,
                        const TimeWindow& window, int batches = 10);

}  // namespace windbob::estimate
