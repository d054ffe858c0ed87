#pragma once
// What every run of a campaign's camera shares: the pivot's image position, the
// true vertical (pivot → rest), and which image direction is downwind.
//   pivot     from the manifest, or the circle fit of the free swing's arc
//             (its slowest third: fast centres are blur streaks, biased inward)
//             with the arc's radius given by the ball's apparent size: L times
//             the pixels per metre of a ball of known diameter (pivot_fit.h),
//             so a short swing with the pivot outside the frame is enough
//   vertical  median direction of the wind runs' still starts; without wind
//             runs, the centre of the free swing's oscillation (midpoints of
//             successive turning points)
//   downwind  from the manifest, or the sign of the wind runs' mean deflection
//   pose      with intrinsics and a tracked free swing: the camera's pan, tilt
//             and roll against the swing plane and the pivot's depth
//             (camera_pose.h), which the ray–sphere solve then uses
// Measuring θ from this vertical, not from the image's y axis, removes camera roll.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/kinematics/ball_track.h"
#include "pipeline/kinematics/camera_pose.h"
#include "pipeline/kinematics/circle_fit.h"
#include "pipeline/kinematics/perspective.h"
#include "pipeline/kinematics/pivot_fit.h"
#include "pipeline/kinematics/still_start.h"

namespace windbob::kinematics {

struct CameraSettings {
  std::optional<Eigen::Vector2d> pivot_px;  // manifest camera.pivot_px
  std::optional<int> downwind_sign;         // +1: downwind is image +x (after roll)
  double length_m = 0.62;                   // L, pivot to ball centre
  // The ball's size and what is known of it and of L (1σ), for the arc's radius
  // L·(apparent radius px)/(ball radius m); ball_radius_m 0: no radius prior.
  double ball_radius_m = 0.02;
  double ball_radius_sigma_m = 2.5e-4;
  double length_sigma_m = 0.002;
  // The tracker's apparent radius is a thresholded disc: its systematic error,
  // taken as this many pixels whatever the resolution.
  double radius_bias_px = 0.3;
  // Pinhole intrinsics (manifest camera.focal_px / principal_px): with them θ
  // and φ come from the ball's 3-D position (perspective.h); without, θ is the
  // image angle about the pivot and φ is not measured.
  std::optional<Intrinsics> intrinsics;
  StillOptions still;
  double rest_max_angle_deg =
      3;  // a still start further from the vertical is no rest (a held release)
};

struct CameraGeometry {
  Eigen::Vector2d pivot_px = Eigen::Vector2d::Zero();
  std::string pivot_source;  // manifest | fit
  std::optional<PivotFit> pivot_fit;
  // The free swing's circle and its bottom (the rest a blower-off still start
  // should sit at); radius 0 without a tracked free swing.
  double free_swing_radius_px = 0;
  std::optional<Eigen::Vector2d> free_swing_rest_px;
  Eigen::Vector2d rest_px = Eigen::Vector2d::Zero();  // campaign rest position
  std::string vertical_source;                        // wind_still_starts | free_swing_centre
  int downwind_sign = 1;
  std::string downwind_source;     // manifest | wind_deflection | default
  std::optional<CameraPose> pose;  // fitted to the free swing (intrinsics only)
  std::string pose_note;           // why there is none, when intrinsics were given
  Eigen::Vector2d down() const { return (rest_px - pivot_px).normalized(); }
};

// Angle of image point p about the pivot, from the given downward direction,
// positive towards image +x when the vertical is image +y (i.e. towards
// (down.y, −down.x)).
double image_angle_rad(const Eigen::Vector2d& pivot, const Eigen::Vector2d& down,
                       const Eigen::Vector2d& p);

// The arc's radius L·(pixels per metre) from the run's apparent ball radii
// (their median), with its 1σ; nothing when the track has no radii or
// settings.ball_radius_m is 0.
std::optional<RadiusPrior> radius_prior(const RunTrack& run, const CameraSettings& settings);

// Throws std::invalid_argument with a clear reason when the runs do not allow it
// (no free swing and no manifest pivot, no vertical, …), naming the manifest
// key that would settle it.
CameraGeometry camera_geometry(const std::vector<RunTrack>& runs, const CameraSettings& settings);

}  // namespace windbob::kinematics
