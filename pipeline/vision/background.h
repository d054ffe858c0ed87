#pragma once
// The scene behind the ball. The camera is fixed, so what the ball covers in one
// frame was seen in others: in the still first frames the ball hangs elsewhere
// (at rest, or held for the release), and that is where the background is
// learnt (later frames are left alone: no risk of learning the ball or its
// string into it). Known per pixel, the background replaces the planes
// fitted to a ring around the ball, which cannot follow a cluttered scene (a
// bookshelf's edge, books, a mug): there the ball's coverage — and with it the
// centre — stays unbiased. Luma (above black) and the ball-chroma projection
// alpha (colour.h) are kept at full resolution; a global gain per frame absorbs
// the lighting's flicker.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/vision/colour.h"

namespace windbob::vision {

class StaticBackground {
 public:
  // From still frames, leaving out the disc of radius exclude_px around the
  // ball and, when the pivot is known, the string (a band along pivot → ball).
  void init(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma, ChromaSiting siting,
            cv::Point2d ball_px, double exclude_px, const std::optional<cv::Point2d>& pivot_px);
  bool empty() const { return luma_.empty(); }
  // Whether every pixel of r (image coordinates, inside the frame) is known.
  bool known(const cv::Rect& r) const;
  cv::Mat luma(const cv::Rect& r) const { return luma_(r); }    // CV_32F, above black
  cv::Mat alpha(const cv::Rect& r) const { return alpha_(r); }  // CV_32F, raw (no hue gate)
  cv::Mat perp(const cv::Rect& r) const { return perp_(r); }    // CV_32F, chroma units
  // Over r (inside the frame): alpha of the ball alone, (alpha − aB) / (1 − aB),
  // where the background is known and not itself nearly ball-coloured; then
  // mask = alpha >= threshold.
  void unmix(const cv::Rect& r, const cv::Mat& raw_alpha, cv::Mat& alpha, cv::Mat& mask, double threshold) const;

 private:
  cv::Mat luma_, alpha_, perp_, known_;  // known_: CV_8U, 255 where seen
};

}  // namespace windbob::vision
