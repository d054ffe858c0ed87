#pragma once
// windbob-calibrate: board frames → corners → calibration → an OpenCV
// calibration file (and, with a store, its `camera` table).

#include <string>

#include "pipeline/calibrate/camera_calibration.h"

namespace windbob::calibrate {

struct CalibrateOptions {
  std::string input;        // board video or image folder
  std::string output_file;  // .yml/.yaml/.xml; empty: <input>.calibration.yml beside the input
  std::string store;        // empty: no store
  BoardGeometry board;
  CalibrationOptions calibration;
  int every = 1;  // every n-th video frame
};

struct CalibrateOutcome {
  CameraCalibrationResult result;
  std::vector<BoardView> views;
  long frames_read = 0;
  std::string output_file;
  std::string report;  // human-readable: f, c, distortion, RMS, per-view errors
};

CalibrateOutcome run_calibrate(const CalibrateOptions& options);

}  // namespace windbob::calibrate
