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

#include "datasets/video_encoder.h"

namespace windbob::video::testing {

struct ClipSpec {
  int width = 640, height = 360;
  double fps = 30;
  int n_frames = 60;
  // Frame k's time; empty: k / fps. For variable frame rates (write_video with
  // EncoderOptions::ticks_per_s) — fps then only sets the exposure.
  std::vector<double> frame_times_s;
  // Frame k's number drawn as a 12-bit code in the top-left corner
  // (read_frame_code), so a test knows which frame it decoded.
  bool frame_code = false;
  // True ball centre at time t_s (frame k at its frame time, mid-exposure).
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
  std::vector<double> t_s;  // frame times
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
// Encodes through libavcodec (datasets/video_encoder.h): any codec and
// container it has, B-frames and the timestamp resolution as the options say,
// frame k at its frame time. With a display rotation the file holds the frames
// as a sensor turned the other way would record them, so that a player turning
// them as told shows the spec's (width x height) picture and the truth holds
// for what it shows.
ClipTruth write_video(const ClipSpec& spec, const std::string& path,
                      const synth::EncoderOptions& options);
// Writes frame_00000.png, … into dir (created).
ClipTruth write_png_sequence(const ClipSpec& spec, const std::string& dir);

// The frame number drawn by ClipSpec::frame_code, read from a shown luma plane;
// -1 when the code is not there (e.g. a frame shown turned or mirrored).
int read_frame_code(const cv::Mat& y);

// Truth helpers for the default swinging path used by several tests.
std::function<cv::Point2d(double)> pendulum_path(cv::Point2d pivot_px, double length_px,
                                                 double amplitude_rad, double period_s,
                                                 double rest_s = 0);

}  // namespace windbob::video::testing
