#pragma once
// Renders one run's frames: the static background (painted once) with, per
// frame, only a region around the moving things redrawn — the string, the ball
// averaged over its exposure (motion blur: discs at sub-exposure positions,
// analytic anti-aliased coverage, Lambert shading and a specular glare), and a
// hand when one passes. The frame is kept in YUV 4:2:0 and only the redrawn
// region is re-converted; then the "sensor" adds lighting flicker (global gain)
// and noise (σ ≈ 2 levels in Y, 1.2 in U/V) to a copy, which is what the
// encoder gets.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "datasets/camera.h"

namespace windbob::synth {

// What moves in one frame, in pixels.
struct FrameContent {
  Eigen::Vector2d pivot_px;
  std::vector<Eigen::Vector2d> ball_centres_px;  // across the exposure, in time order
  double ball_radius_px = 0;
  bool hand = false;
  Eigen::Vector2d hand_px = Eigen::Vector2d::Zero();  // palm centre
  double hand_scale = 1;                              // 1 at 1080p
  double time_s = 0;                                  // for the flicker
};

// The ball as rendered before noise, for tests and the occlusion flag:
// alpha = exposure-averaged coverage in [0, 1] over `roi` (image coordinates).
struct BallLayer {
  cv::Rect roi;
  cv::Mat1f alpha;
  cv::Mat3f premultiplied_bgr;
};

struct SensorOptions {
  double noise_y = 2.0, noise_uv = 1.2;  // σ in 8-bit levels
  double flicker = 0.01;                 // relative amplitude of the lighting flicker
  uint64_t seed = 1;
};

class FrameRenderer {
 public:
  FrameRenderer(cv::Mat3b background_bgr, const SensorOptions& sensor);

  // The ball's colour (BGR, 0..255; pink by default) and whether only its half
  // away from the pivot has it (the other half nearly white).
  void set_ball_colour(const cv::Vec3f& bgr, bool two_tone);

  // Renders the frame; the returned I420 image (with noise) stays valid until
  // the next call.
  const cv::Mat& render(const FrameContent& content);

  // Of the last render: the ball layer, the fraction of the ball the hand
  // covered, and the clean BGR frame (before flicker, noise and compression).
  const BallLayer& ball() const { return ball_; }
  double occluded_fraction() const { return occluded_fraction_; }
  const cv::Mat3b& clean_bgr() const { return frame_bgr_; }

 private:
  void draw_string(const FrameContent& c, const cv::Rect& region);
  void draw_ball(const FrameContent& c);
  void draw_hand(const FrameContent& c, const cv::Rect& hand_box);
  void update_yuv(const cv::Rect& region);
  void apply_sensor(double time_s);

  cv::Mat3b background_bgr_, frame_bgr_;
  cv::Mat background_i420_, clean_i420_, out_i420_;
  std::vector<cv::Mat> noise_bank_;  // int8 noise planes, (rows + 64) × cols
  std::mt19937_64 rng_;
  SensorOptions sensor_;
  cv::Rect dirty_;  // region that differs from the background in frame_bgr_
  BallLayer ball_;
  double occluded_fraction_ = 0;
  double flicker_phase_ = 0;
  cv::Vec3f ball_bgr_;
  bool two_tone_ = false;
  // The ball's colour at a point (dx, dy) from its centre, away from the pivot along `away`.
  cv::Vec3f ball_colour_at(double dx, double dy, const Eigen::Vector2d& away) const;
};

// Centroid of an alpha layer in image coordinates (x right, y down).
Eigen::Vector2d alpha_centroid_px(const BallLayer& layer);

}  // namespace windbob::synth
