#pragma once
// A camera bumped between runs: a wind run's still start (blower off, the ball
// hanging at rest) must sit at the bottom of the free swing's circle about the
// pivot. Wind can only move a resting ball along that circle, downstream (and
// so up); a still start off the circle, or upstream of the bottom, by many σ
// means the camera moved. The whole offset is then taken as the camera's
// translation, and the run gets the campaign's pivot shifted by it.
//
// Conservative: the tolerance is the larger of k·σ (the still start's mean and
// the fitted circle's position at its bottom) and a floor in pixels for what the σ leave out (the
// free swing's centre, the tracker's systematic error on a still ball).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "pipeline/kinematics/camera_geometry.h"
#include "pipeline/kinematics/still_start.h"

namespace windbob::kinematics {

struct CameraShiftOptions {
  double k_sigma = 5;
  double floor_px = 1.0;
};

struct CameraShiftCheck {
  double radial_px = 0;      // |still − pivot| − R: > 0 further from the pivot than the circle
  double tangential_px = 0;  // along the circle from its bottom, > 0 downwind
  double tolerance_px = 0;
  bool moved = false;
  Eigen::Vector2d shift_px = Eigen::Vector2d::Zero();  // still − free swing's bottom, when moved
  std::string message;                                 // one line: the numbers and the decision
};

// Nothing when the geometry has no free swing bottom to compare with.
std::optional<CameraShiftCheck> check_camera_shift(const CameraGeometry& geometry,
                                                   const StillStart& still,
                                                   const CameraShiftOptions& options = {});

}  // namespace windbob::kinematics
