#pragma once
// Automatic colour range (when the manifest gives none): in the still first
// frames, find the roundest pink blob under a broad prior, then fit the HSV range
// to that ball's own pixels (glare excluded), wide enough for its shading and
// tight enough to exclude off-pink background objects.

#include <optional>
#include <vector>

#include "pipeline/vision/tracker_params.h"
#include "pipeline/video/yuv_frame.h"

namespace windbob::vision {

struct ColourCalibration {
  HsvRange range;
  cv::Point2d centre_px;  // where the ball rests in the first frame
  double radius_px = 0;
  std::vector<cv::Point2d> distractors_px;  // other round pink things
  int n_pixels = 0;                         // ball pixels the range was fitted to
};

// frames: the first few frames (their planes valid). nullopt when no ball-like
// pink blob is found.
std::optional<ColourCalibration> calibrate_colour(const std::vector<video::YuvFrame>& frames,
                                                  const TrackerParams& params);

}  // namespace windbob::vision
