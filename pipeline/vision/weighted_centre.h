#pragma once
// The ball's centre as the centroid of its coverage (each pixel's share covered
// by the ball, from luma and chroma against the background under it: the learnt
// scene where it is known, else planes fitted to a ring around the ball), less
// an offset calibrated against the luma outline of the ball where it is sharp:
// on still frames, or at the swing's turning points. Shading, glare and chroma
// siting move the coverage centroid by an offset the ball keeps however it
// moves; motion blur, which biases any threshold's centroid, does not move it.

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "pipeline/video/yuv_frame.h"
#include "pipeline/vision/background.h"
#include "pipeline/vision/blobs.h"
#include "pipeline/vision/colour.h"
#include "pipeline/vision/tracker_params.h"

namespace windbob::vision {

// The residuals of the ring around the ball about a background model.
struct RingNoise {
  double rms_l = 0, rms_a = 0;  // luma, alpha
  double cov_la = 0;            // they share their noise (both come from the same RGB)
  // Correlation of neighbouring pixels' residuals (a codec's blocks and
  // smoothing spread its noise over several pixels).
  double rho_l = 0, rho_a = 0;
};

class WeightedCentre {
 public:
  WeightedCentre(const ChromaModel& chroma, const TrackerParams& params)
      : chroma_(chroma), params_(params) {}

  // Forgets the calibrated offsets.
  void reset();
  bool calibrated() const { return calibrated_; }

  // Calibrates the offsets on still frames of the ball (balls[i]: the ball
  // found in frames[i], nullopt where none was; radius_px: the track's): the
  // median offset of each way of weighting from the luma outline's centre.
  // False, and uncalibrated, when fewer than half the frames show the ball's
  // outline or the outline moves.
  bool calibrate(const std::vector<video::YuvFrame>& frames,
                 const std::vector<std::optional<Blob>>& balls, double radius_px,
                 const StaticBackground& scene);
  // The same at the swing's turning points (the ball momentarily sharp), when
  // the still frames could not calibrate it (the ball held beside clutter, say)
  // but the scene it swings through is learnt: offsets are gathered until there
  // are enough.
  void calibrate_in_flight(const video::YuvFrame& frame, const Blob& b, double speed,
                           double radius_px, const StaticBackground& scene);

  // The calibrated centre of a ball accepted in the frame: nullopt when the
  // background there is not smooth enough or it disagrees with the mask's
  // centroid by more than shading and blur can. ring_disturbed: something is
  // beside the ball that the still scene did not have (a hand), and may hide
  // part of it.
  // sigma_px: the centre's 1σ from the pixel noise of the background model's
  // ring, carried through the coverage to its centroid (the white part of its
  // error only: shading, blur and the codec add slower errors).
  struct Result {
    std::optional<cv::Point2d> centre_px;
    std::optional<double> sigma_px;
    bool ring_disturbed = false;
  };
  Result centre(const video::YuvFrame& frame, const Blob& b, double speed, double radius_px,
                const StaticBackground& scene);

  // The offsets of the coverage model over the whole ball (blurred frames).
  std::optional<cv::Point2d> centre_bias_px() const { return centre_bias_[0]; }
  std::optional<cv::Point2d> alpha_bias_px() const { return alpha_bias_[0]; }
  // Frames centred by it; those where it could not be had (cluttered
  // background) or disagreed with the mask's centroid; those whose background
  // was the learnt scene (not planes).
  std::int64_t frames() const { return frames_; }
  std::int64_t failed() const { return failed_ + disagreed_; }
  std::int64_t static_background_frames() const { return static_background_frames_; }

 private:
  // Coverage-weighted centre over a box around the blob (raw, before the
  // calibrated offset); nullopt when the background there is not smooth.
  // chroma_only: the chroma coverage alone (luma's background cluttered).
  // rim_only: the mask's interior counts as covered (an unblurred ball).
  // sigma_px, when given, gets the centroid's 1σ (Result::sigma_px).
  std::optional<cv::Point2d> raw(const video::YuvFrame& frame, const Blob& b, double speed,
                                 double radius_px, const StaticBackground& scene, bool chroma_only,
                                 bool rim_only, double* sigma_px = nullptr);
  // The background under the ball in w_bl_, w_ba_ (luma, alpha over outer):
  // from the learnt scene, or planes fitted to the ring (w_dist_ in (band,
  // band + ring]); false when neither holds there.
  bool static_background_under(const cv::Rect& outer, double band, double ring, const cv::Mat& A,
                               const StaticBackground& scene);
  bool background_planes(const cv::Rect& outer, double band, double ring, const cv::Mat& A,
                         bool chroma_only);

  ChromaModel chroma_;
  TrackerParams params_;
  // The ring's residuals about the last background model: the pixel noise
  // the coverage inherits.
  RingNoise noise_;
  // Calibrated offsets of either, [1] with the rim only.
  std::optional<cv::Point2d> centre_bias_[2], alpha_bias_[2];
  bool calibrated_ = false;
  std::vector<cv::Point2d>
      flight_offsets_[2];        // weighted centre − outline centre at turning points
  bool ring_disturbed_ = false;  // set by static_background_under
  std::int64_t frames_ = 0, failed_ = 0, disagreed_ = 0, static_background_frames_ = 0;
  cv::Mat w_alpha_, w_raw_, w_mask_, w_luma_, w_dist_, w_bl_, w_ba_, w_bp_, w_perp_, w_inner_;
  std::vector<float> res_l_, res_a_;  // scratch for the ring's residuals
};

}  // namespace windbob::vision
