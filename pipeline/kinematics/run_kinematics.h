#pragma once
// A run's angle history from its ball track and the camera geometry: the run's
// rest position (its own still start when that hangs on the vertical, else the
// campaign's), θ from the pivot → rest direction with θ > 0 downwind, and θ̇, θ̈
// by pipeline/signal.
//   With camera intrinsics (settings.intrinsics): each centre's viewing ray meets
//   the sphere |p − pivot| = L (perspective.h); θ is the in-plane angle θ_xz
//   and φ the azimuth out of the camera's plane; the ball's centre p_m in the
//   pivot frame is kept too. With the camera's fitted pose (camera_pose.h) the
//   solve turns the pivot frame by it, with the campaign's vertical.
//   A wind run whose still start is off the free swing's circle was filmed
//   after the camera moved (camera_shift.h): its pivot is shifted by the offset.
//   Without: θ is the image angle about the pivot (a ball off the swing plane is
//   then seen at a perspective-magnified angle) and φ is left empty (NaN).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/kinematics/camera_geometry.h"
#include "pipeline/kinematics/camera_shift.h"
#include "pipeline/signal/derivatives.h"

namespace windbob::kinematics {

struct RunReference {
  Eigen::Vector2d rest_px = Eigen::Vector2d::Zero();
  std::optional<double> rest_radius_px;
  std::string rest_source;                             // still_start | campaign
  double length_px = 0;                                // pivot to rest
  double pixels_per_m = 0;                             // length_px / L
  std::optional<double> pivot_depth_m;                 // camera → swing plane, with intrinsics
  std::optional<Eigen::Vector3d> camera_centre_m;      // in the pivot frame, with intrinsics
  Eigen::Vector2d pivot_px = Eigen::Vector2d::Zero();  // this run's (shifted when moved)
  std::optional<CameraShiftCheck> camera_check;        // wind runs with a still start
  // Relative 1σ of θ left by the fitted pivot's σ along the vertical (θ ∝ 1/L
  // in pixels for small angles); nothing for a manifest pivot.
  std::optional<double> theta_scale_sigma;
};

struct AngleSample {
  std::int64_t frame = 0;
  double t_s = 0;
  double theta_rad = 0, theta_dot_rad_s = 0, theta_ddot_rad_s2 = 0, phi_rad = 0;  // NaN: none
  // θ's 1σ: the centre's σ across the string, and the fitted pivot's (NaN
  // where the tracker gave the centre none).
  double sigma_theta_rad = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d p_m =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  // with intrinsics
};

struct RunKinematics {
  RunReference reference;
  std::vector<AngleSample> samples;  // one per frame of the track
  signal::DerivativeOptions filter;
  double sample_rate_hz = 0;
  std::int64_t n_grazing = 0;  // rays that missed the sphere (closest point taken)
};

RunKinematics run_kinematics(const RunTrack& run, const CameraGeometry& camera,
                             const CameraSettings& settings,
                             const signal::DerivativeOptions& filter);

}  // namespace windbob::kinematics
