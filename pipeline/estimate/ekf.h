#pragma once
// The EKF estimator (docs/physics.md): the sampled-data extended Kalman filter. State
// x = [θ, θ̇, W] with ẋ = f(x) = [θ̇, planar_theta_ddot(θ, θ̇, W), 0] from the
// model; process noise drives θ̈ (unmodelled forces) and W (a random walk);
// measurement z_k = θ_k + v_k at each frame. Between frames the mean and the
// covariance (Ṗ = F P + P Fᵀ + Q, F analytic) are integrated together with RK4,
// as is the transition matrix Φ (Φ̇ = F Φ) the RTS smoother needs. A frame
// without a ball is predicted through, never measured.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/estimate/angle_history.h"
#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

// Defaults suit 30 fps video of the standard ball; see each line for what it
// means physically. All are settable from windbob-estimate.
// σ of v_k comes from AngleNoiseOptions (theta_noise in still_noise.h).
struct EkfOptions : AngleNoiseOptions {
  // Spectral density of Ẇ (white): W drifts by sqrt(q·t), e.g. 0.1 m/s in 1 s
  // for the default. Larger tracks gusts faster and is noisier.
  double wind_walk_m2_s3 = 0.01;
  // Spectral density of unmodelled θ̈ (turbulent buffeting, model error).
  double accel_noise_rad2_s3 = 1e-3;
  // Prior: θ from the first frame with a ball, θ̇ = 0, W as given.
  double initial_wind_m_s = 0;
  double initial_wind_sigma_m_s = 3.0;
  double initial_theta_dot_sigma_rad_s = 0.3;
  double max_step_s = 1.0 / 120;  // RK4 substep between frames
  // Reject a measurement whose innovation exceeds gate·sqrt(S) (a tracking
  // glitch); 0 disables. After gate_max_rejections frames rejected in a row
  // the next is accepted whatever it says: then the filter lags a real change
  // (the blower ramping up), and refusing the data would make it diverge.
  double gate_sigma = 0;
  int gate_max_rejections = 2;
};

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// The filter at one frame: before (pred) and after (filt) its measurement.
struct EkfStep {
  Vector3 x_pred, x_filt;
  Matrix3 P_pred, P_filt;
  Matrix3 phi;  // transition from the previous frame (identity at the first)
  double innovation_rad = 0;
  double innovation_sigma_rad = 0;
  bool measured = false;  // a θ was used at this frame
  bool rejected = false;  // a θ was there but failed the gate
};

struct EkfPass {
  std::vector<EkfStep> steps;  // one per history frame
  double measurement_noise_rad = 0;
  std::string measurement_noise_source;  // given | still start | whole run | moving ball | floor
  double measurement_noise_still_rad = 0, measurement_noise_moving_rad = 0;  // the candidates
  // Frames whose own σ (AngleHistory::sigma_theta_rad) exceeded the run's
  // measurement noise, and so were weighted by it instead.
  std::int64_t frames_above_floor = 0;
  EkfOptions options;
};

// ẋ = f(x), through model::planar_theta_ddot.
Vector3 ekf_dynamics(const model::ParamsD& params, const Vector3& x);
// F = ∂f/∂x (analytic, planar_partials).
Matrix3 ekf_jacobian(const model::ParamsD& params, const Vector3& x);

// Mean, covariance and transition matrix from t to t + dt in RK4 substeps.
struct Propagated {
  Vector3 x;
  Matrix3 P, phi;
};
Propagated ekf_propagate(const model::ParamsD& params, const Vector3& x, const Matrix3& P,
                         const Matrix3& Q, double dt_s, double max_step_s);

// Throws std::invalid_argument when no frame has a ball.
EkfPass run_ekf(const model::ParamsD& params, const AngleHistory& history,
                const EkfOptions& options = {});

// Mean normalised innovation squared (innovation² / S) over the measured
// frames of the pass's second half (after the start-up transient): ≈ 1 when the noise settings
// match the data, < 1 when the process noise is generous (steady wind), ≫ 1 when the model or R is
// too optimistic. NaN without measured frames.
double mean_nis(const EkfPass& pass);

// The filtered W and its σ at every frame; residual = innovation, outlier =
// rejected by the gate. Method name "ekf".
WindSeries ekf_wind(const AngleHistory& history, const EkfPass& pass);

}  // namespace windbob::estimate
