#pragma once
// The EKF in three dimensions: the sampled-data extended Kalman filter on the
// model's singularity-free Cartesian form. State x = [p (3), ṗ (3), w_x, w_y]
// with ẋ = [ṗ, model::cartesian_acceleration(p, ṗ, w), 0, 0]; process noise
// drives p̈ (unmodelled forces, each axis) and the wind's components (random
// walks). Between frames the mean follows RK4 substeps and the covariance the
// substeps' transition matrices (third-order series of F h; F by Ceres Jets
// through the model).
//
// Measurement: the ball's image, not its 3-D position. The ray–sphere solve
// turns a pixel into a point whose depth error grows without bound as the ball
// nears the vertical (the ray grazes the sphere there), while the image is
// measured equally well everywhere; so each frame's position from kinematics
// is reprojected into a camera at the stored camera centre looking at the
// pivot (normalised coordinates, an exact inverse of the solve), and the filter
// predicts that image from its state. Two pseudo-measurements keep the state
// on the string's sphere: |p| − L = 0 and p·ṗ / L = 0 (tight σ). Frames
// without a position are predicted through. Method name "ekf_3d".

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "pipeline/estimate/position_history.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

struct Ekf3dOptions {
  // σ of the normalised image coordinates (pixels over focal length); 0
  // measures it on the still start (its scatter), floor below.
  double image_noise = 0;
  double still_duration_s = 1.5;
  double min_image_noise = 1e-6;
  // Spectral densities: each wind component's random walk, (m/s)²/s, as the
  // planar EKF's; unmodelled acceleration per axis, (m/s²)²·s (the planar
  // 1e-3 (rad/s²)²·s times L²).
  double wind_walk_m2_s3 = 0.01;
  double accel_noise_m2_s3 = 4e-4;
  double initial_wind_sigma_m_s = 3.0;
  double initial_position_sigma_m = 0.02, initial_velocity_sigma_m_s = 0.3;
  double constraint_sigma_m = 1e-4;  // of |p| − L and of p·ṗ/L (m/s)
  double max_step_s = 1.0 / 120;
};

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Matrix8 = Eigen::Matrix<double, 8, 8>;

struct Ekf3dStep {
  Vector8 x_pred, x_filt;
  Matrix8 P_pred, P_filt;
  Matrix8 phi;  // transition from the previous frame (identity at the first)
  bool measured = false;
  double innovation_m = std::nan("");  // image innovation times the ball's distance
};

struct Ekf3dPass {
  std::vector<Ekf3dStep> steps;  // one per history frame
  double image_noise = 0;
  std::string image_noise_source;  // given | still start | floor
  // Mean normalised innovation squared per image component over the measured
  // frames of the second half: ≈ 1 when the noise settings fit the data.
  double mean_nis = std::nan("");
  Ekf3dOptions options;
};

// Throws std::invalid_argument when no frame has a position.
Ekf3dPass run_ekf_3d(const model::ParamsD& params, const PositionHistory& history,
                     const Ekf3dOptions& options = {});

// Speed, direction and their σ from states and covariances (a pass's filtered
// ones, or a smoother's).
WindVectorSeries wind_vector_of(const PositionHistory& history, const std::vector<Vector8>& x,
                                const std::vector<Matrix8>& P, const std::string& method);
WindVectorSeries ekf_3d_wind(const PositionHistory& history, const Ekf3dPass& pass);

}  // namespace windbob::estimate
