#pragma once
// A calibration-board video: a printed chessboard held in front of the
// campaign's camera (same resolution, focal length and lens) at many poses,
// one pose per frame, with its truth (the camera's K and distortion, each
// view's pose and the projected inner corners). What windbob-calibrate reads.
//
// Rendered by inverse mapping, so the lens is the generator's own exactly: every
// output pixel is split into S×S sub-pixels, each undistorted to its viewing
// ray, the ray meets the board's plane, and the board's pattern is evaluated
// there analytically (no texture sampling); the pixel is the sub-pixels' mean.
// Board frame: inner corner (i, j) at (i·square, j·square, 0), i along the
// board's columns; z is the board's normal away from the camera.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "datasets/camera.h"
#include "datasets/video_encoder.h"

namespace windbob::synth {

struct BoardSpec {
  int inner_cols = 9, inner_rows = 6;  // inner corners (a 10 × 7-square board)
  double square_m = 0.03;
  int views = 40;
  int supersample = 4;        // S: S×S sub-pixels per pixel
  double sensor_noise = 1.0;  // σ of the added noise, 8-bit levels
  uint64_t seed = 1;          // the poses and the noise
  // The nearest and farthest board distance; the poses are drawn so that the
  // board's centre falls in every cell of a 5 × 4 grid over the image, in turn,
  // which puts corners near the frame's edges where the distortion is largest.
  double min_distance_m = 0.55, max_distance_m = 0.95;
  double max_tilt_deg = 35;  // about the board's own x and y axes
};

struct BoardView {
  Eigen::Matrix3d board_to_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  // board origin, camera frame
  std::vector<Eigen::Vector2d> corners_px;  // through the lens, row by row (i fastest)
};

struct BoardTruth {
  BoardSpec spec;
  PinholeCamera camera;
  std::vector<BoardView> views;
  std::vector<Eigen::Vector3d> object_points_m() const;  // board frame, as corners_px
};

// The poses and projections alone (no pixels): deterministic in spec.seed.
BoardTruth board_poses(const PinholeCamera& camera, const BoardSpec& spec);
// The normalised ideal ray (x, y) of every sub-pixel, row-major over pixels and
// then sub-pixels: the lens undistorted once for all views (floats: 8 bytes
// per sub-pixel, 59 MB at 640×360 with S = 4).
std::vector<Eigen::Vector2f> board_rays(const PinholeCamera& camera, int supersample);
// One view's grey image (8 bit, before noise).
cv::Mat1b render_board_view(const PinholeCamera& camera, const BoardSpec& spec,
                            const BoardView& view, const std::vector<Eigen::Vector2f>& rays);
// Renders every view into `video_path` (one frame per view at 2 fps) and
// returns the truth.
BoardTruth render_board_video(const PinholeCamera& camera, const BoardSpec& spec,
                              const std::string& video_path, const EncoderOptions& encoder = {});

nlohmann::json board_truth_to_json(const BoardTruth& truth);
void write_board_truth(const BoardTruth& truth, const std::string& path);  // throws naming the file

}  // namespace windbob::synth
