#pragma once
// Frame-by-frame ball tracking on YUV frames:
// predict the centre from the last detections, search a region of interest
// around it (colour conversion only there), and fall back to a half-resolution
// search of the whole frame when the ball is not found. Each frame gets a
// detection with a status; a frame without a complete, credible ball gets no
// centre ('occluded' when the track expects it inside the image, 'lost'
// otherwise, 'rejected' for a ball-coloured blob that is not a ball).

#include <optional>
#include <vector>

#include "pipeline/store/detections.h"
#include "pipeline/vision/acquisition.h"
#include "pipeline/vision/background.h"
#include "pipeline/vision/blobs.h"
#include "pipeline/vision/luma_outline.h"
#include "pipeline/vision/tracker_params.h"
#include "pipeline/vision/weighted_centre.h"

namespace windbob::vision {

class BallTracker {
 public:
  // range finds the ball in whole frames; chroma measures it in the region of interest.
  BallTracker(const HsvRange& range, const ChromaModel& chroma, const TrackerParams& params);

  // Seeds the track (e.g. from colour calibration): centre, radius, and places
  // where round pink things that are not the ball sit.
  void seed(std::int64_t frame, cv::Point2d centre_px, double radius_px,
            std::vector<cv::Point2d> distractors_px);

  // Calibrates the weighted centre (TrackerParams::calibrated_centre) on still
  // frames of the ball at the seeded place: its offset from the outline's
  // centre there (shading, glare, chroma siting) is the offset it keeps however
  // the ball moves or blurs. Returns whether it could (else the mask centroid
  // is used, until the swing's turning points calibrate it: when the scene is
  // learnt, see learn_background).
  bool calibrate_centre(const std::vector<video::YuvFrame>& still_frames);
  // The offsets (of the coverage model over the whole ball: blurred frames).
  std::optional<cv::Point2d> centre_bias_px() const { return centre_.centre_bias_px(); }
  std::optional<cv::Point2d> alpha_bias_px() const { return centre_.alpha_bias_px(); }

  // Learns the scene behind the ball (TrackerParams::static_background) from
  // still frames of the ball at the seeded place; returns whether it could.
  bool learn_background(const std::vector<video::YuvFrame>& still_frames);
  // The same with no still stretch: from frames spread over the run and where
  // the ball was in each (nullopt: not found), as a temporal median.
  bool learn_background_moving(const std::vector<video::YuvFrame>& frames,
                               const std::vector<std::optional<cv::Point2d>>& ball_px);

  // The frame's detection (frame and t_s left for the caller to set).
  store::Detection process(const video::YuvFrame& frame);

  std::int64_t full_searches() const { return full_searches_; }
  // Frames whose centre is the calibrated weighted centre; those where it could
  // not be had (cluttered background) or disagreed with the mask's centroid.
  std::int64_t weighted_frames() const { return centre_.frames(); }
  std::int64_t weighted_failed() const { return centre_.failed(); }
  double radius_px() const { return radius_px_; }
  // Frames whose weighted centre stood on the learnt background (not planes).
  std::int64_t static_background_frames() const { return centre_.static_background_frames(); }

 private:
  struct Found {
    enum Kind { kNothing, kBall, kPartial, kRejected } kind = kNothing;
    Blob blob;
  };
  Found search_roi(const video::YuvFrame& frame, cv::Rect roi, cv::Point2d predicted,
                   bool may_grow);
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
  cv::Mat alpha_, raw_alpha_, mask_;  // the region of interest's chroma coverage (scratch)
  StaticBackground background_;       // the scene behind the ball, once learnt
  WeightedCentre centre_;
  bool in_calibration_ = false;  // calibrate_centre is looking at still frames
};

}  // namespace windbob::vision
