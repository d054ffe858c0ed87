#pragma once
// Frame-by-frame ball tracking on YUV frames (DESIGN §3 "Video → angles"):
// predict the centre from the last detections, search a region of interest
// around it (colour conversion only there), and fall back to a half-resolution
// search of the whole frame when the ball is not found. Each frame gets a
// detection with a status; a frame without a complete, credible ball gets no
// centre ('occluded' when the track expects it inside the image, 'lost'
// otherwise, 'rejected' for a ball-coloured blob that is not a ball).

#include <optional>
#include <vector>

#include "pipeline/store/detections.h"
#include "pipeline/vision/blobs.h"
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

class BallTracker {
 public:
  // range finds the ball in whole frames; chroma measures it in the region of interest.
  BallTracker(const HsvRange& range, const ChromaModel& chroma, const TrackerParams& params);

  // Seeds the track (e.g. from colour calibration): centre, radius, and places
  // where round pink things that are not the ball sit.
  void seed(std::int64_t frame, cv::Point2d centre_px, double radius_px,
            std::vector<cv::Point2d> distractors_px);

  // The frame's detection (frame and t_s left for the caller to set).
  store::Detection process(const video::YuvFrame& frame);

  std::int64_t full_searches() const { return full_searches_; }
  double radius_px() const { return radius_px_; }

 private:
  struct Found {
    enum Kind { kNothing, kBall, kPartial, kRejected } kind = kNothing;
    Blob blob;
  };
  Found search_roi(const video::YuvFrame& frame, cv::Rect roi, cv::Point2d predicted, bool may_grow);
  Found judge(const Blob& b, const video::YuvFrame& frame, double speed) const;
  std::optional<cv::Point2d> predict(std::int64_t frame, double* speed_px_per_frame) const;
  bool near_distractor(cv::Point2d p) const;
  store::Detection accept(std::int64_t frame, const Blob& b);

  HsvRange range_;
  ChromaModel chroma_;
  TrackerParams params_;
  double radius_px_ = 0;  // the track's ball radius (unblurred frames)
  struct Seen {
    std::int64_t frame;
    cv::Point2d centre;
  };
  std::vector<Seen> history_;  // last few detections
  std::vector<cv::Point2d> distractors_;
  int missed_ = 0;
  std::int64_t full_searches_ = 0;
  double last_speed_ = 0;
  cv::Mat alpha_, raw_alpha_, mask_;  // scratch, reused
  Blob refine(const Blob& b, const cv::Rect& roi, const video::YuvFrame& frame, double speed) const;
};

}  // namespace windbob::vision
