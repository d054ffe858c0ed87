#pragma once
// The dynamic estimator (docs/physics.md): at every frame, the W that makes the model's planar
// equation θ̈ = f(θ, θ̇, W) hold, solved in least squares with Ceres over a short
// window of frames (W taken constant across it) so that noisy data, which has
// no exact root, gives a residual that shows where the model and data disagree.

#include "pipeline/estimate/angle_history.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

struct DynamicOptions {
  // Frames k−h … k+h (those with data, clipped at the ends) share one W.
  // h = 0 solves each frame's equation alone (its residual is then ~0).
  int window_half_width = 2;
  // σ of θ̈; 0 measures it on the still start (still_theta_ddot_noise_rad_s2),
  // or, without one, takes the run's median window residual.
  double acceleration_noise_rad_s2 = 0;
  double still_duration_s = 1.5;
  double min_acceleration_noise_rad_s2 = 1e-6;  // floor for noise-free input
  // A frame is an outlier when its window's RMS residual exceeds this many
  // times the larger of σ(θ̈) and the run's median residual, or when the solver
  // fails.
  double outlier_factor = 4.0;
};

// residual: RMS of θ̈_measured − f(θ, θ̇, W) over the window, rad/s².
// sigma_m_s: σ_θ̈ / sqrt(Σ (∂f/∂W)²) over the window (linearised).
// Method name "dynamic". Needs θ̇ and θ̈ in the history.
WindSeries estimate_dynamic(const model::ParamsD& params, const AngleHistory& history,
                            const DynamicOptions& options = {});

}  // namespace windbob::estimate
