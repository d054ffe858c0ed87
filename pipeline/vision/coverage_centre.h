#pragma once
// The ball's centre as the centroid of its coverage, with no calibration: each
// pixel's share covered by the ball, from luma and chroma against background
// planes fitted to a ring around it (the mask's own alpha where the ring is
// cluttered). The calibrated weighted centre (weighted_centre.h) is the
// default; this one serves where no still frames calibrate an offset and the
// ball is rendered without shading (TrackerParams::coverage_weighted_centre).

#include <opencv2/core.hpp>

#include "pipeline/video/yuv_frame.h"
#include "pipeline/vision/blobs.h"
#include "pipeline/vision/colour.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

// A region of interest's chroma coverage, as chroma_alpha gives it.
struct RoiChroma {
  const cv::Mat& alpha;      // gated alpha
  const cv::Mat& raw_alpha;  // before the hue gate
  const cv::Mat& mask;       // alpha >= the model's threshold
};

// b (found in roi) with its centre at its coverage's centroid, and its area the
// total coverage (coverage_area) when the background model held; b itself when
// the centroid moved too far from the mask's (a bad model).
Blob coverage_centre(const Blob& b, const cv::Rect& roi, const video::YuvFrame& frame, double speed,
                     const RoiChroma& roi_chroma, const ChromaModel& chroma,
                     const TrackerParams& params);

}  // namespace windbob::vision
