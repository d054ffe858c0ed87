#pragma once
// Colour work on YUV frames, only where it is needed: a region of interest at
// full resolution (chroma upsampled bilinearly with the right sample siting), or
// the whole frame at chroma resolution for a search. The ball's colour range is
// an OpenCV HSV box (H 0..179, S and V 0..255), hue wrapping through 0 when
// low > high (pink sits near the wrap).

#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/video/yuv_frame.h"

namespace windbob::vision {

struct HsvRange {
  cv::Vec3d low{0, 0, 0}, high{179, 255, 255};
  bool hue_wraps() const { return low[0] > high[0]; }
  bool contains(const cv::Vec3b& hsv) const;
};

// Where chroma sample (0, 0) sits in luma pixels: H.264/MPEG-2 4:2:0 default
// ("left") is (0, 0.5); JPEG/MPEG-1 ("center") is (0.5, 0.5).
struct ChromaSiting {
  double x_px = 0, y_px = 0.5;
};

// BGR of roi (in luma pixels) of the frame.
void yuv_roi_to_bgr(const video::YuvFrame& frame, const cv::Rect& roi, cv::Mat& bgr,
                    ChromaSiting siting = {});
// The whole frame at half resolution (luma averaged 2x2), for searching.
void yuv_frame_to_bgr_half(const video::YuvFrame& frame, cv::Mat& bgr);
// The frame's chroma planes at half the luma resolution: 4:2:0's own planes,
// others resized.
void half_chroma(const video::YuvFrame& frame, cv::Mat& u, cv::Mat& v);

// 255 where an HSV image is inside the range.
void hsv_mask(const cv::Mat& hsv, const HsvRange& range, cv::Mat& mask);

}  // namespace windbob::vision

namespace windbob::vision {

// The ball in the chroma plane alone: its mean chroma offset d = (Cb, Cr) − 128.
// A pixel's coverage estimate alpha = (c − 128)·d / |d|² is linear in how much of
// the pixel the ball covers over any grey background, whatever its brightness —
// unlike HSV saturation — so a threshold on it, and alpha-weighted moments, put
// the edge where it truly is. perp (distance from the ball's chroma line) keeps
// out other hues.
struct ChromaModel {
  double du = 0, dv = 0;          // ball chroma offset (Cb − 128, Cr − 128)
  double alpha_threshold = 0.45;  // mask: alpha at least this
  double perp_tolerance = 10;     // and at most this far off the line (chroma units)
  // Luma above black per unit alpha of the ball's own pixels: shading scales
  // the ball's luma and chroma alike, so with the background's luma this turns
  // (alpha, luma) into a coverage that shading does not bias. 0 = unknown.
  double luma_per_alpha = 0;
  double norm() const { return std::hypot(du, dv); }
};

// alpha (CV_32F, coverage estimate; 0 off the ball's chroma line) and mask (CV_8U 0/255) of roi
// (luma pixels), chroma upsampled bilinearly to full resolution with the given siting.
void chroma_alpha(const video::YuvFrame& frame, const cv::Rect& roi, const ChromaModel& model,
                  cv::Mat& alpha, cv::Mat& mask, ChromaSiting siting = {},
                  cv::Mat* raw_alpha = nullptr,  // alpha before zeroing other hues
                  cv::Mat* perp = nullptr);      // signed distance from the ball's chroma line

// Luma of black for the frame's range (16 limited, 0 full).
double black_luma(const video::YuvFrame& frame);

// A chroma model for an HSV range given without samples (its central colour).
ChromaModel chroma_model_from_hsv(const HsvRange& range);

// Fits the model to the ball's pixels inside radius 0.8 r of centre in the given
// (still) frames; glare (low chroma) is left out.
ChromaModel fit_chroma_model(const std::vector<video::YuvFrame>& frames, cv::Point2d centre_px,
                             double radius_px, ChromaSiting siting = {});

}  // namespace windbob::vision
