#pragma once
// The camera's intrinsics and lens distortion from views of a board:
// cv::calibrateCamera (Brown–Conrady k1, k2, p1, p2, and k3 on request) or
// cv::fisheye::calibrate (equidistant k1..k4), with each view's RMS
// reprojection error from its own fitted pose.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/calibrate/board_corners.h"
#include "pipeline/config/calibration_file.h"

namespace windbob::calibrate {

struct BoardView {
  std::string frame;  // frame index or image file name
  std::vector<cv::Point2f> corners_px;
};

struct CalibrationOptions {
  bool fisheye = false;
  bool estimate_k3 = false;  // k3 trades off against k2 unless the corners reach far out
};

struct CameraCalibrationResult {
  campaign::CameraCalibration camera;  // rms_px set
  std::vector<double> view_rms_px;     // per view, in the order given
};

// Throws std::runtime_error when there are fewer than 3 views.
CameraCalibrationResult calibrate_camera(const std::vector<BoardView>& views,
                                         const BoardGeometry& board, cv::Size image_size,
                                         const CalibrationOptions& options);

}  // namespace windbob::calibrate
