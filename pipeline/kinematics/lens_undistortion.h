#pragma once
// Undoing the lens before any geometry: each measured ball centre (and the
// manifest's pivot pixel) is mapped to where an ideal pinhole camera with the
// same principal point and a square focal length f = √(fx·fy) would image it,
// by cv::undistortPoints (or cv::fisheye::undistortPoints) with P = that
// pinhole's K. Only the centres are mapped, never whole frames: a few thousand
// points per run. Everything downstream (pivot fit, angles, perspective solve)
// then sees a pinhole image; the detection table keeps the raw centres.

#include <Eigen/Core>
#include <vector>

#include "pipeline/config/calibration_file.h"
#include "pipeline/kinematics/ball_track.h"
#include "pipeline/kinematics/perspective.h"

namespace windbob::kinematics {

class LensUndistortion {
 public:
  explicit LensUndistortion(const campaign::CameraCalibration& camera);

  // The ideal pinhole the centres are mapped into.
  Intrinsics ideal() const { return ideal_; }
  Eigen::Vector2d undistort(const Eigen::Vector2d& px) const;
  // Every seen sample's centre, and its apparent radius scaled by the lens's
  // local magnification there (the mean of the mapped radial and tangential
  // offsets of a point one radius away).
  void undistort_track(RunTrack& track) const;

 private:
  std::vector<Eigen::Vector2d> undistort_all(const std::vector<Eigen::Vector2d>& px) const;
  campaign::CameraCalibration camera_;
  Intrinsics ideal_;
};

}  // namespace windbob::kinematics
