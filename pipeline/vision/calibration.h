#pragma once
// Automatic colour range (when the manifest gives none): in the still first
// frames, find the roundest pink blob under a broad prior, then fit the HSV range
// to that ball's own pixels (glare excluded), wide enough for its shading and
// tight enough to exclude off-pink background objects.

#include <optional>
#include <vector>

#include "pipeline/video/yuv_frame.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

struct ColourCalibration {
  HsvRange range;
  cv::Point2d centre_px;  // where the ball rests in the first frame
  double radius_px = 0;
  std::vector<cv::Point2d> distractors_px;  // other round pink things
  int n_pixels = 0;                         // ball pixels the range was fitted to
};

// The HSV range of an object's own pixels (OpenCV HSV): hue about their
// circular mean, wide enough for the shading, saturation and value from
// below; glare (far less saturated than the rest) is left out. nullopt with
// fewer than 10 pixels.
struct HsvFit {
  HsvRange range;
  int n_pixels = 0;  // the pixels it was fitted to (glare left out)
};
std::optional<HsvFit> fit_hsv_range(const std::vector<cv::Vec3b>& hsv_pixels);

// frames: the first few frames (their planes valid). nullopt when no ball-like
// pink blob is found.
std::optional<ColourCalibration> calibrate_colour(const std::vector<video::YuvFrame>& frames,
                                                  const TrackerParams& params);

}  // namespace windbob::vision
