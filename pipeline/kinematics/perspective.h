#pragma once
// The ball's 3-D position from one side-on pinhole camera (the frame of docs/physics.md).
//
// A ball off the swing plane is magnified about the principal point, not the
// pivot, so its image angle about the pivot is not its in-plane angle: at 60–70 %
// throttle the ±7 mm depth motion of turbulent wind costs 0.07–0.10° rms. With
// the camera's intrinsics (focal length f and principal point c, undistorted
// image) the ball's viewing ray is known, and the ball lies on the sphere
// |p − pivot| = L: their intersection is the ball's centre.
//
// Assumptions: the optical axis is perpendicular to the swing plane (the x–z
// plane through the pivot), so the pivot and the ball at rest share one depth
//   D = f L / ℓ_rest      (ℓ_rest: pivot → rest distance in pixels)
// and the camera's roll about its axis is what the image direction pivot → rest
// (`down`) measures. Of the ray's two intersections with the sphere the one
// nearer the plane is taken: the other lies 0.23–0.44 m nearer the camera for
// the default 1080p camera (θ 0–90°), so the solve holds while the ball stays
// within about 0.1 m of the plane on the camera's side (any distance beyond).
//
// World frame (docs/physics.md): origin at the pivot, x downwind (image `side` times
// the downwind sign), z up (−down), y = z × x. With downwind to the image right,
// +y points away from the camera. Angles:
//   θ_xz = atan2(x, −z)   the in-plane angle the planar model uses (kinematics
//                         stores it as theta_rad; 0 on the vertical, > 0 downwind)
//   φ    = atan2(y, x)    the spherical azimuth of n = (sinθ cosφ, sinθ sinφ, −cosθ),
//                         as truth.json's phi_rad; its noise is the depth noise
//                         over L sinθ, so it means little within a few degrees of
//                         the vertical.
//
// The depth cue is first order: the distance from the pivot in the image grows by
// (ℓ − d_c·u_r) δy / D for a depth change δy (ℓ the pivot distance, d_c the
// offset from the principal point, u_r the radial unit vector), 0.26 px/mm at rest
// for the default 1080p camera. The apparent radius changes by only 0.02 px/mm
// and is not used.

#include <Eigen/Core>
#include <optional>

namespace windbob::kinematics {

struct Intrinsics {
  double focal_px = 0;
  Eigen::Vector2d principal_px = Eigen::Vector2d::Zero();
};

struct BallPosition {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();  // pivot frame, metres
  double theta_xz_rad = 0, phi_rad = 0;
  // The ray missed the sphere (the ball imaged farther from the pivot than L
  // allows: noise or a length error): the point is taken in the swing plane,
  // at length L along the image direction (θ_xz = the image angle), φ = NaN.
  bool grazing = false;
};

class PerspectiveSolver {
 public:
  // `down`: unit image vector pivot → rest; `downwind_sign`: +1 when downwind
  // is `side` = (down.y, −down.x) (image +x without roll); `length_px`: pivot →
  // rest in pixels, with the ball at rest in the swing plane.
  PerspectiveSolver(const Intrinsics& intrinsics, const Eigen::Vector2d& pivot_px,
                    const Eigen::Vector2d& down, int downwind_sign, double length_m,
                    double length_px);
  // An oblique camera: the pivot frame turned by `rotation` (camera_pose.h's
  // R) and the pivot at `pivot_depth_m` along its pixel's ray.
  PerspectiveSolver(const Intrinsics& intrinsics, const Eigen::Vector2d& pivot_px,
                    const Eigen::Vector2d& down, int downwind_sign, double length_m,
                    double pivot_depth_m, const Eigen::Matrix3d& rotation);

  double pivot_depth_m() const { return pivot_cam_.z(); }
  // The camera centre in the pivot frame (where the 3-D estimators view the ball from).
  Eigen::Vector3d camera_centre_m() const;
  // The ball whose centre is imaged at `px`.
  BallPosition solve(const Eigen::Vector2d& px) const;
  // The image of a pivot-frame point (the inverse, for tests and checks).
  Eigen::Vector2d project(const Eigen::Vector3d& p_m) const;

 private:
  Eigen::Vector3d to_camera(const Eigen::Vector3d& p_m) const;

  Intrinsics k_;
  Eigen::Vector3d pivot_cam_;            // pivot in camera coordinates (x right, y down, z forward)
  Eigen::Vector3d down_cam_, side_cam_;  // world −z and world x·sign in camera coordinates
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();  // R of the pose
  Eigen::Vector3d plane_normal_cam_;                        // B R ŷ: the swing plane's normal
  int sign_ = 1;
  double length_m_ = 0;
};

}  // namespace windbob::kinematics
