// windbob-calibrate: the camera's intrinsics and lens distortion from a video
// or a folder of images of a chessboard, into an OpenCV calibration file (and
// the store's camera table). A thin main over calibrate::run_calibrate.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/calibrate/run_calibrate.h"
#include "stages/common/command_line.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Calibrate the camera from a chessboard filmed at many poses (tilted, near the frame's\n"
      "edges and corners): corners by cv::findChessboardCorners + cornerSubPix, then\n"
      "cv::calibrateCamera (or cv::fisheye::calibrate). Writes an OpenCV YAML/XML file\n"
      "(camera_matrix, distortion_coefficients, image_width, image_height) for the manifest's\n"
      "camera.calibration_file, and prints f, c, the distortion and the reprojection errors.\n\n"
      "Example:\n"
      "  windbob-calibrate board.mp4 --cols 9 --rows 6 --square-m 0.03 --out camera.yml --store "
      "c.sqlite\n",
      "windbob-calibrate"};
  calibrate::CalibrateOptions opt;
  bool verbose = false;
  app.add_option("input", opt.input, "board video, or a folder of images")->required();
  app.add_option(
      "--out", opt.output_file,
      "calibration file to write (.yml, .yaml or .xml; default INPUT.calibration.yml, or "
      "calibration.yml inside a folder)");
  app.add_option("--store", opt.store, "also record it in this campaign store's camera table");
  app.add_option("--cols", opt.board.inner_cols, "inner corners along a row of the board")
      ->capture_default_str();
  app.add_option("--rows", opt.board.inner_rows, "inner corners along a column")
      ->capture_default_str();
  app.add_option("--square-m", opt.board.square_m,
                 "side of a square in metres (scales only the poses)")
      ->capture_default_str();
  app.add_option("--every", opt.every, "use every N-th video frame")->capture_default_str();
  app.add_flag("--fisheye", opt.calibration.fisheye,
               "OpenCV's fisheye model (k1..k4) instead of Brown-Conrady");
  app.add_flag("--k3", opt.calibration.estimate_k3, "also estimate k3 (default fixed at 0)");
  stages::add_verbose_option(app, verbose);
  if (const auto status = stages::parse_command_line(app, argc, argv, verbose)) return *status;
  if (opt.calibration.fisheye && opt.calibration.estimate_k3) {
    stages::report_error(app.get_name(),
                         "--k3 is for the Brown-Conrady model; --fisheye always has k1..k4");
    return stages::kExitUsage;
  }
  try {
    const auto out = calibrate::run_calibrate(opt);
    std::cout << out.report;
  } catch (const std::exception& e) {
    stages::report_error(app.get_name(), e.what());
    return stages::kExitFailed;
  }
  return stages::kExitOk;
}
