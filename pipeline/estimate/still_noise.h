#pragma once
// Noise levels measured on the still start of a run (the ball hangs at rest for
// the first seconds before the blower ramps up), so that the filters are told
// how noisy this video's angles are instead of guessing.

#include <cmath>
#include <string>

#include "pipeline/estimate/angle_history.h"

namespace windbob::estimate {

// 1.4826 × median absolute deviation: the standard deviation of Gaussian data,
// unmoved by a few outliers. NaNs are ignored; NaN when no value is finite.
double robust_sigma(std::vector<double> values);

// σ of θ over the first `still_duration_s` of the history: the scatter about a
// fitted straight line (a slow drift is not noise), after dropping glitches
// beyond 4σ of a first guess from second differences. NaN when fewer than 5
// frames have a ball.
double still_theta_noise_rad(const AngleHistory& h, double still_duration_s);

// σ of θ over the whole run from second differences of consecutive frames
// (RMS of the smallest 95 %, corrected for the trimming): an upper bound (swinging adds to it) for
// runs whose still start has no angles. NaN when fewer than 5 such triples exist.
double run_theta_noise_rad(const AngleHistory& h);

// σ of θ while the ball moves: the robust fourth-difference noise
// (signal/noise_floor.h) of the angles after the wind has settled
// (settled_window.h; when no settling is found, after the first
// `still_duration_s`).
// The tracker's frame-to-frame error on a moving, blurred ball is many times
// its error on the still ball (≈ 40× at quarter scale), and fourth differences
// do not mistake the swing for it. NaN when fewer than 5 runs of five
// consecutive angles exist.
double moving_theta_noise_rad(const AngleHistory& h, double still_duration_s);

// How an estimator learns σ of θ: told it, or measured on the run (theta_noise
// below), never below the floor.
struct AngleNoiseOptions {
  // σ of θ; 0 measures it on the still start, or on the whole run when the
  // still start has no angles.
  double measurement_noise_rad = 0;
  double still_duration_s = 1.5;
  double min_measurement_noise_rad = 1e-5;  // floor for noise-free input
};

// The angle noise the estimators use and where it came from.
struct NoiseEstimate {
  double sigma_rad = 0;
  std::string source;  // "given" | "still start" | "whole run" | "moving ball" | "floor"
  double still_rad = std::nan("");   // the still-start (or whole-run) estimate
  double moving_rad = std::nan("");  // moving_theta_noise_rad
};
// `given` > 0 wins; else the smaller of the still-start and whole-run
// estimates (both only over-estimate, when the ball moves), or the moving
// ball's noise when that is clearly larger (by over 25 %: the still ball
// understates the error of a moving one); never below `floor_rad`.
NoiseEstimate theta_noise(const AngleHistory& h, double given_rad, double still_duration_s,
                          double floor_rad);

// σ of θ̈ over the same still start (robust scale about its median). NaN when
// fewer than 5 frames have finite θ̈.
double still_theta_ddot_noise_rad_s2(const AngleHistory& h, double still_duration_s);

}  // namespace windbob::estimate
