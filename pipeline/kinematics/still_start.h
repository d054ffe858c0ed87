#pragma once
// The still start of a run: the first seconds during which the ball hangs
// motionless. Detected, not assumed: from the first seen frames the still span
// grows while the ball stays within a tolerance of where it started (a few times
// the detection noise), and ends where it leaves; the last part before it
// leaves is dropped so the ramp-up of the blower does not bias the mean.

#include <optional>

#include "pipeline/kinematics/ball_track.h"

namespace windbob::kinematics {

struct StillOptions {
  double seed_window_s = 0.5;     // the first span, whose median and noise set the tolerance
  double min_tolerance_px = 0.4;  // never tighter than this
  double noise_multiple = 6;      // tolerance = max(min, multiple × noise std)
  double max_noise_px = 1.5;      // a seed noisier than this is motion, not stillness
  double min_still_s = 0.5;       // a shorter still span is no still start
  double trim_end_s = 0.2;        // dropped before the ball leaves
};

struct StillStart {
  size_t begin = 0, end = 0;                 // sample indices [begin, end) averaged
  double x_px = 0, y_px = 0, radius_px = 0;  // mean position and radius
  double noise_px = 0;                       // std of the positions about the mean
  double duration_s = 0;
};

// Nothing when the run does not start still (e.g. a free swing released at once).
std::optional<StillStart> find_still_start(const std::vector<BallSample>& samples,
                                           const StillOptions& options = {});

}  // namespace windbob::kinematics
