#pragma once
// The scene behind the ball. The camera is fixed, so what the ball covers in one
// frame was seen in others: in the still first frames the ball hangs elsewhere
// (at rest, or held for the release), and that is where the background is
// learnt (later frames are left alone: no risk of learning the ball or its
// string into it). Known per pixel, the background replaces the planes
// fitted to a ring around the ball, which cannot follow a cluttered scene (a
// bookshelf's edge, books, a mug): there the ball's coverage — and with it the
// centre — stays unbiased, and the ball's mask does not spread onto a
// background of similar chroma. Kept as the still frames' mean YUV frame (a
// few MB at 1080p); its luma and chroma coverage are made for a region when
// asked, like a frame's. A run with no still stretch learns it instead from
// frames spread over the whole run (init_moving: a temporal median with each
// frame's ball left out).

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/vision/colour.h"

namespace windbob::vision {

class StaticBackground {
 public:
  // From still frames (chroma coverage measured with the ball's model), leaving out the disc of
  // radius exclude_px around the ball and, when the pivot is known, the string (a band along pivot
  // → ball).
  void init(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma,
            ChromaSiting siting, cv::Point2d ball_px, double exclude_px,
            const std::optional<cv::Point2d>& pivot_px);
  // From frames spread over a run whose ball moves (no still stretch): the
  // per-pixel median of the frames, each without the disc of radius
  // exclude_px around its ball (ball_px, one per frame; nullopt = not found,
  // the frame is not used) and its string; known where enough frames saw it.
  void init_moving(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma,
                   ChromaSiting siting, const std::vector<std::optional<cv::Point2d>>& ball_px,
                   double exclude_px, const std::optional<cv::Point2d>& pivot_px);
  bool empty() const { return known_.empty(); }
  // Whether every pixel of r (image coordinates, inside the frame) is known.
  bool known(const cv::Rect& r) const;
  // The background over r, as chroma_alpha gives a frame's: luma above black,
  // raw alpha and perp (CV_32F).
  void at(const cv::Rect& r, cv::Mat& luma, cv::Mat& alpha, cv::Mat& perp) const;
  // Over r (inside the frame), where the background is known and not itself
  // nearly ball-coloured: alpha of the ball alone, (alpha − aB) / (1 − aB),
  // from the frame's raw alpha; then mask = alpha >= the model's threshold.
  // Pixels of another hue (alpha gated to 0) stay so.
  void unmix(const cv::Rect& r, double alpha_threshold, const cv::Mat& raw_alpha, cv::Mat& alpha,
             cv::Mat& mask) const;

 private:
  void finish(const ChromaModel& chroma, ChromaSiting siting);  // the coverage planes of mean_
  video::YuvFrame mean_;                                        // owns its planes
  cv::Mat known_;                                               // CV_8U, 255 where seen
  cv::Mat tinted_;  // CV_8U, 255 where seen and of a chroma that shifts the ball's
  static constexpr double kAlphaScale = 4096, kPerpScale = 128;  // fixed point
  cv::Mat alpha_q_, perp_q_;  // CV_16S: the mean's raw alpha and perp
  cv::Mat gated_, mask_;      // scratch for init
  mutable cv::Mat alpha_;     // scratch
};

}  // namespace windbob::vision
