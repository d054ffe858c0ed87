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
#include "pipeline/vision/background.h"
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

// The centre of a still ball's outline in luma (full resolution, so no chroma
// siting or subsampling in it): along rays from c0, the point where luma
// crosses halfway between its levels just inside and just outside radius r
// (local levels, so shading does not move it), then a least-squares circle
// with outliers (the string, clutter) dropped. nullopt when too few rays see an
// edge. radius_px (if given) gets the circle's radius.
std::optional<cv::Point2d> luma_circle_centre(const video::YuvFrame& frame, cv::Point2d c0,
                                              double r, double* radius_px = nullptr);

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
  std::optional<cv::Point2d> centre_bias_px() const { return centre_bias_[0]; }
  std::optional<cv::Point2d> alpha_bias_px() const { return alpha_bias_[0]; }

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
  std::int64_t weighted_frames() const { return weighted_frames_; }
  std::int64_t weighted_failed() const { return weighted_failed_ + weighted_disagreed_; }
  double radius_px() const { return radius_px_; }
  // Frames whose weighted centre stood on the learnt background (not planes).
  std::int64_t static_background_frames() const { return static_background_frames_; }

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
  cv::Mat alpha_, raw_alpha_, mask_;  // scratch, reused
  Blob refine(const Blob& b, const cv::Rect& roi, const video::YuvFrame& frame, double speed) const;
  // Coverage-weighted centre of the ball over a box around the blob (raw, before
  // the calibrated offset); nullopt when the background there is not smooth.
  // chroma_only: the chroma coverage alone (luma's background cluttered).
  // rim_only: the mask's interior counts as covered (an unblurred ball).
  std::optional<cv::Point2d> weighted_centre(const video::YuvFrame& frame, const Blob& b,
                                             double speed, bool chroma_only, bool rim_only);
  // The background under the ball in w_bl_, w_ba_ (luma, alpha over outer):
  // from the learnt scene, or planes fitted to the ring (w_dist_ in (band,
  // band + ring]); false when neither holds there.
  bool static_background_under(const cv::Rect& outer, double band, double ring, const cv::Mat& A);
  bool background_planes(const cv::Rect& outer, double band, double ring, const cv::Mat& A,
                         bool chroma_only);
  StaticBackground background_;
  bool ring_disturbed_ = false;  // set by static_background_under
  std::int64_t static_background_frames_ = 0;
  // Calibrated offsets of either, [1] with the rim only.
  std::optional<cv::Point2d> centre_bias_[2], alpha_bias_[2];
  bool calibrated_ = false;
  bool in_calibration_ = false;
  void calibrate_in_flight(const video::YuvFrame& frame, const Blob& b, double speed);
  std::vector<cv::Point2d>
      flight_offsets_[2];  // weighted centre − outline centre at turning points
  std::int64_t weighted_frames_ = 0, weighted_failed_ = 0, weighted_disagreed_ = 0;
  cv::Mat w_alpha_, w_raw_, w_mask_, w_luma_, w_dist_, w_bl_, w_ba_, w_bp_, w_perp_, w_inner_;
  std::vector<float> res_l_, res_a_;  // scratch for weighted_centre
};

}  // namespace windbob::vision
