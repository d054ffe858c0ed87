#pragma once
// Finding the ball with no track to follow: a search of the whole frame, at
// half resolution, for round blobs of the ball's colour. It starts a track,
// and finds the ball again when the track has lost it.

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/vision/blobs.h"
#include "pipeline/vision/colour.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

// A ball found by searching a whole frame, with the other round ball-coloured
// things seen there (remembered as distractors).
struct Acquisition {
  Blob ball;
  std::vector<cv::Point2d> others_px;
};

// Searches the whole frame (at half resolution) for round blobs in range and
// returns the most ball-like one; nullopt when there is none.
std::optional<Acquisition> acquire_ball(const video::YuvFrame& frame, const HsvRange& range,
                                        const TrackerParams& params);

// The largest ball radius a frame can hold: a share of its height.
double max_radius_px(const TrackerParams& p, const video::YuvFrame& f);

}  // namespace windbob::vision
