#pragma once
// Small synthetic clips for tests and benchmarks, made at test time with known
// truth: a shaded pink ball with a specular glare on a cluttered background
// (off-pink objects, optionally a pink non-circular distractor and a grey
// occluder the ball passes behind), sensor noise and motion blur. Anti-aliased by
// supersampling, so the true centre is exact to well below 0.1 px. Not the
// campaign generator (datasets/); a self-contained oracle for this module.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace windbob::video::testing {

struct ClipSpec {
  int width = 640, height = 360;
  double fps = 30;
  int n_frames = 60;
  // True ball centre at time t_s (frame k is at t = k / fps, mid-exposure).
  std::function<cv::Point2d(double t_s)> centre_px;
  double radius_px = 14;
  cv::Scalar ball_bgr{180, 105, 255};  // hot pink
  double exposure_fraction = 0.5;      // shutter open for this part of the frame interval
  bool clutter = true;                 // off-pink rectangles and discs
  cv::Rect clutter_area;               // where the clutter goes; empty = anywhere
  bool pink_distractor = false;        // a pink bar (not round) in a fixed place
  cv::Rect occluder;                   // grey post in front of the ball; empty = none
  double noise_sigma = 2;
  std::uint64_t seed = 1;
};

struct ClipTruth {
  std::vector<cv::Point2d> centre_px;
  std::vector<bool> fully_visible;  // whole disc inside the image and not behind the occluder
  std::vector<bool> hidden;         // any part behind the occluder or outside the image
};

// Renders every frame (BGR) to sink in order and returns the truth.
ClipTruth render_clip(const ClipSpec& spec,
                      const std::function<void(int frame, const cv::Mat& bgr)>& sink);

// Encodes with the ffmpeg CLI (libx264, yuv420p). faststart puts the MP4 index
// first, so a truncated copy still opens and its truncation must be detected.
ClipTruth write_mp4(const ClipSpec& spec, const std::string& path, int crf = 16,
                    bool faststart = false);
// Writes frame_00000.png, … into dir (created).
ClipTruth write_png_sequence(const ClipSpec& spec, const std::string& dir);

// Truth helpers for the default swinging path used by several tests.
std::function<cv::Point2d(double)> pendulum_path(cv::Point2d pivot_px, double length_px,
                                                 double amplitude_rad, double period_s,
                                                 double rest_s = 0);

}  // namespace windbob::video::testing
