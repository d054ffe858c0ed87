#pragma once
// A camera calibration file as OpenCV's calibration sample writes it
// (cv::FileStorage, YAML or XML by the file's extension): image_width,
// image_height, camera_matrix (3×3), distortion_coefficients (1×N or N×1),
// optionally avg_reprojection_error, and windbob's own key distortion_model
// ("pinhole": Brown–Conrady k1, k2, p1, p2[, k3[, k4, k5, k6]], the default;
// "fisheye": OpenCV's equidistant k1..k4). windbob-calibrate writes these
// files; the manifest's camera.calibration_file reads them.

#include <optional>
#include <string>
#include <vector>

namespace windbob::campaign {

struct CameraCalibration {
  int image_width_px = 0, image_height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;  // pixel centres at integers
  std::vector<double> distortion;                     // OpenCV's order
  bool fisheye = false;
  std::optional<double> rms_px;  // avg_reprojection_error, when the file has it

  // The focal length of square pixels the undistorted image gets: √(fx·fy).
  double square_focal_px() const;
  bool has_distortion() const;  // any coefficient non-zero
};

// Throws windbob::InputError naming the file and the key: missing file, not a
// FileStorage document, a missing or malformed key, a non-positive size or
// focal length, a distortion vector of a length OpenCV does not use.
CameraCalibration read_calibration_file(const std::string& path);
// Writes YAML (.yml, .yaml) or XML (.xml); throws std::runtime_error naming the file.
void write_calibration_file(const std::string& path, const CameraCalibration& calibration);

// Checks a distortion vector's length for the model (pinhole: 4, 5, 8, 12 or
// 14; fisheye: 4); returns the problem or "" when fine.
std::string distortion_length_problem(size_t n, bool fisheye);

}  // namespace windbob::campaign
