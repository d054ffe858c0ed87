#pragma once
// Typed access to the camera's calibration (schema 011): one `camera` row per
// calibration and its `camera_view` rows.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct CameraViewRecord {
  int view = 0;
  std::string frame;  // frame index or image file name
  double rms_px = 0;
  std::vector<std::array<double, 2>> corners_px;
};

struct CameraRecord {
  std::int64_t calibration_id = 0;  // set by insert_camera_calibration
  std::string created_at, source;
  std::optional<std::string> calibration_file;
  std::string model = "pinhole";  // pinhole | fisheye
  int image_width_px = 0, image_height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::vector<double> distortion;
  double rms_px = 0;
  std::string board_json;  // pattern, inner_cols, inner_rows, square_m
  std::int64_t n_frames = 0, n_views = 0;
};

// Inserts the calibration and its views (in one transaction of the caller's,
// or its own); returns the calibration_id.
std::int64_t insert_camera_calibration(const Database& db, const CameraRecord& camera,
                                       const std::vector<CameraViewRecord>& views);
std::optional<CameraRecord> latest_camera_calibration(const Database& db);
std::vector<CameraViewRecord> list_camera_views(const Database& db, std::int64_t calibration_id);

}  // namespace windbob::store
