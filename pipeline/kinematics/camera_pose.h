#pragma once
// The camera's pose relative to the pivot frame, from the free swing.
//
// perspective.h's square camera looks perpendicularly at the swing plane: with
// the image direction pivot → rest (`down`) and the downwind sign it maps the
// pivot frame to camera coordinates by an orthonormal basis B (world x → the
// image's downwind side, y → the optical axis, z → −down). A camera that looks
// at the plane obliquely sees, instead, the pivot frame turned first:
//   c = P + B · R(pan, tilt) · p,   R = R_x(tilt) R_z(pan)
// with P the pivot in camera coordinates (depth D along the pivot pixel's ray)
// and R_a(α) the right-handed rotation by α about axis a of the pivot frame:
// pan turns about the vertical (> 0 carries downwind, +x, away from the
// camera, towards +y), tilt about the horizontal in-plane axis x (> 0 lifts the
// far side, +y: the camera looks down on the rest). Both zero is the square
// camera exactly. There is no third angle: a turn about y, the plane's normal,
// carries the circle onto itself, so the swing cannot measure it; the image
// direction pivot → rest (`down`) fixes it, as for the square camera (exact
// when the pivot is imaged on the principal point's column or row, and off by
// a fraction of the tilt times the pivot's offset over the focal length
// otherwise).
//
// The free swing (released in its plane, in still air) moves on a circle of
// radius L about the pivot in the plane y = 0. For a trial pose each centre's
// viewing ray meets that plane at one point; the pose and D are the values
// that put those points at distance L from the pivot (least squares, Ceres,
// autodiff; Huber loss against the blur streaks of the fastest frames). Their
// 1σ come from the fit's covariance scaled by its residual scatter, as if the
// centres' errors were independent; the tracker's are not quite (blur, the
// thresholded outline), and on rendered video the angles missed the truth by
// 2–9 of these σ (0.03–0.2°): read them as a lower bound. The pivot pixel is
// held where the camera geometry put it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "pipeline/kinematics/perspective.h"

namespace windbob::kinematics {

struct CameraPose {
  double pan_rad = 0, tilt_rad = 0;
  double pivot_depth_m = 0;  // camera centre → pivot along the optical axis
  double pan_sigma_rad = 0, tilt_sigma_rad = 0, pivot_depth_sigma_m = 0;
  double rms_px = 0;  // of the radial residuals (metres scaled by f / D)
  int n_points = 0;
  std::string solver_report;

  Eigen::Matrix3d rotation() const;
};

// Whether the fitted pose is worth solving with: pan or tilt beyond 1° and
// beyond 3σ. Below that the square solve is as good (a 1° tilt foreshortens
// the swing by 1.5e-4) and does not carry the fit's own error, which on video
// is several times its σ.
inline constexpr double kObliquePoseDeg = 1.0;
bool looks_oblique(const CameraPose& pose);

// R_x(tilt) R_z(pan), templated for the fit's autodiff.
template <typename T>
Eigen::Matrix<T, 3, 3> pose_rotation(const T& pan, const T& tilt) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<T, 3, 3> rz, rx;
  const T zero(0), one(1);
  rz << cos(pan), -sin(pan), zero, sin(pan), cos(pan), zero, zero, zero, one;
  rx << one, zero, zero, zero, cos(tilt), -sin(tilt), zero, sin(tilt), cos(tilt);
  return rx * rz;
}

// The square camera's basis B (columns: world x, y, z in camera coordinates).
Eigen::Matrix3d square_basis(const Eigen::Vector2d& down, int downwind_sign);

struct PoseFitInput {
  Intrinsics intrinsics;
  Eigen::Vector2d pivot_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d down{0, 1};
  int downwind_sign = 1;
  double length_m = 0;
  double initial_depth_m = 0;               // f L / ℓ_rest, the square camera's
  std::vector<Eigen::Vector2d> centres_px;  // the free swing's ball centres
};

// Throws std::invalid_argument when fewer than 20 centres are given or the
// solve fails.
CameraPose fit_camera_pose(const PoseFitInput& input);

}  // namespace windbob::kinematics
