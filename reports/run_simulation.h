#pragma once
// The model's counterpart of a measured run, for the simulated overlays of
// Figs. 11 and 12: the ball starts at rest, the blower ramps up to a steady wind,
// and the ramp is placed in time so that the simulated and measured angles first
// rise through the same fraction of their final level together (the videos do
// not record when the blower was switched on).

#include <vector>

#include "pipeline/model/parameters.h"
#include "pipeline/store/report_queries.h"

namespace windbob::reports {

struct SimulatedRun {
  double wind_m_s = 0;
  double wind_start_s = 0;  // start of the ramp, in the run's time
  double ramp_s = 0;
  // At the measured frame times. θ > 0 downwind, planar.
  std::vector<double> t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2;
};

// Mean and standard deviation of the finite θ over the last `window_s` of a run.
struct WindowStats {
  double mean = 0, std = 0;
  int n = 0;
};
WindowStats last_window_theta(const store::AngleTrack& track, double window_s);

// Simulates `params` in a wind of `wind_m_s` reached by a cosine ramp of
// `ramp_s`, sampled at the track's times.
SimulatedRun simulate_like_run(const model::ParamsD& params, const store::AngleTrack& track,
                               double wind_m_s, double ramp_s = 1.0);

}  // namespace windbob::reports
