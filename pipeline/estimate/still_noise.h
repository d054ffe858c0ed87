#pragma once
// Noise levels measured on the still start of a run (the ball hangs at rest for
// the first seconds before the blower ramps up), so that the filters are told
// how noisy this video's angles are instead of guessing.

#include "pipeline/estimate/angle_history.h"

namespace windbob::estimate {

// 1.4826 × median absolute deviation: the standard deviation of Gaussian data,
// unmoved by a few outliers. NaNs are ignored; NaN when no value is finite.
double robust_sigma(std::vector<double> values);

// σ of θ over the first `still_duration_s` of the history: the scatter about a
// fitted straight line (a slow drift is not noise), after dropping glitches
// beyond 4σ of a robust first guess. NaN when fewer than 5 frames have a ball.
double still_theta_noise_rad(const AngleHistory& h, double still_duration_s);

// σ of θ̈ over the same still start (robust scale about its median). NaN when
// fewer than 5 frames have finite θ̈.
double still_theta_ddot_noise_rad_s2(const AngleHistory& h, double still_duration_s);

}  // namespace windbob::estimate
