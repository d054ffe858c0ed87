#pragma once
// Every tracking parameter in one place, with units and defaults (stored with
// each run's results as JSON, and part of the track stage's parameter hash).

#include <optional>

#include <nlohmann/json.hpp>

#include "pipeline/vision/colour.h"

// OpenCV's small vectors as JSON arrays, an empty optional as null.
namespace nlohmann {
template <>
struct adl_serializer<cv::Vec3d> {
  static void to_json(json& j, const cv::Vec3d& v) { j = {v[0], v[1], v[2]}; }
  static void from_json(const json& j, cv::Vec3d& v) {
    for (int i = 0; i < 3; ++i) v[i] = j.at(i).get<double>();
  }
};
template <>
struct adl_serializer<cv::Point2d> {
  static void to_json(json& j, const cv::Point2d& p) { j = {p.x, p.y}; }
  static void from_json(const json& j, cv::Point2d& p) {
    p = {j.at(0).get<double>(), j.at(1).get<double>()};
  }
};
template <typename T>
struct adl_serializer<std::optional<T>> {
  static void to_json(json& j, const std::optional<T>& v) { j = v ? json(*v) : json(); }
  static void from_json(const json& j, std::optional<T>& v) {
    v = j.is_null() ? std::nullopt : std::optional<T>(j.get<T>());
  }
};
}  // namespace nlohmann

namespace windbob::vision {

struct TrackerParams {
  double min_radius_px = 4;           // smaller blobs are never the ball
  double max_radius_fraction = 0.25;  // of the frame height
  // A complete ball: filled area at least this fraction of π r² (less = partly
  // hidden), minor-axis radius within this relative tolerance of the track's
  // radius, convex (solidity), and — when not motion-blurred — an outline close
  // to a circle.
  double min_area_fraction = 0.9;
  double radius_tolerance = 0.12;
  double min_solidity = 0.9;
  double max_radial_spread_radii = 0.05;  // outline's RMS deviation from a circle (≥ 0.6 px)
  double max_asymmetry = 0.065;           // area fraction unlike its 180° turn (blurred or not)
  double blur_elongation = 1.15;          // above: blurred, Hough check skipped
  // Region of interest around the predicted centre: half-size =
  // roi_radii * r + roi_speed_factor * speed + roi_extra_px (grows while missing).
  double roi_radii = 1.8;
  double roi_speed_factor = 0.8;
  double roi_extra_px = 8;
  int max_missed_frames = 15;
  // Centre from coverage-weighted moments (a luma+chroma coverage model over a
  // band around the mask) instead of the calibrated centre below; its coverage
  // also gives the ball's whole area however blurred. Off by default: the
  // calibrated centre is the more exact on windbob-synth's videos, this one on
  // clean, lightly compressed clips. The mask's threshold is alpha_threshold
  // of the ball's chroma.
  bool coverage_weighted_centre = false;
  // Centre from coverage-weighted moments over a box around the ball (luma
  // contrast plus chroma_weight x the chroma coverage, each against a plane
  // fitted to the box's border) minus the offset those moments show on the still
  // ball of the first frames against its luma outline's centre. Shading, glare
  // and chroma siting move the moments by a fixed offset that motion blur
  // keeps, whereas they bias a thresholded mask by an amount that grows with
  // the blur. Used unless coverage_weighted_centre; the background under the
  // ball is the learnt one (static_background) where it is
  // known, else planes fitted to the box's border, and where that border is cluttered the mask
  // centroid is the fallback.
  // Only for balls of at least calibrated_centre_min_radius_px: on smaller ones
  // (quarter scale) chroma is too coarse for it (measured: the free swing's
  // amplitude decay, hence the drag fit, moved).
  bool calibrated_centre = true;
  double chroma_weight = 1.0;
  double calibrated_centre_min_radius_px = 12;
  // The weighted centre measures coverage against the scene learnt from the
  // still first frames wherever they saw it (background.h), rather than planes
  // fitted around the ball, which a cluttered scene breaks.
  bool static_background = true;
  // Slower than this (ball radii per frame) a ball is not blurred: its mask's
  // interior is wholly covered, and only the rim is weighed by coverage.
  double rim_only_max_speed_radii = 0.25;
  // When the still start cannot calibrate the coverage centre: calibrated at
  // this many frames slower than this (px per frame: the turning points, where
  // half a frame's exposure smears the ball by at most 1.5 px).
  double in_flight_calibration_max_speed_px = 3.0;
  int in_flight_calibration_frames = 8;
  double alpha_threshold = 0.35;
  // The background around the ball must be smooth for the coverage model
  // (RMS of the ring's luma and alpha about their fitted planes); beyond the
  // alpha limit the track is dropped and the whole frame searched.
  double max_background_luma_rms = 8, max_background_alpha_rms = 0.08;
  // Total coverage below this fraction of π r²: partly hidden (loose: the
  // coverage model is only approximate on small or compressed balls).
  double min_coverage_fraction = 0.6;
  // Auto colour calibration: candidates in this broad pink box, the range then
  // fitted to the chosen ball's own pixels in the first frames.
  HsvRange prior{{140, 50, 50}, {179, 255, 255}};
  double prior_hue = 165;  // hot pink; breaks ties between round candidates
  int calibration_frames = 5;
  // The first frames are still when the ball in them moves less than this
  // (px): then they calibrate the centre and show the scene; else both come
  // from frames spread over the run (run_sample_frames of them).
  double still_max_motion_px = 1.0;
  int run_sample_frames = 32;
  // No pink ball and no range given: the swinging object (motion_search.h) is
  // what differs from the scene by more than this in |ΔCb| + |ΔCr| (8-bit
  // levels), at least this solid, at most this elongated (its coloured half,
  // or blurred); round below motion_round_elongation when sharpest.
  double motion_chroma_threshold = 12, motion_min_solidity = 0.8;
  double motion_max_elongation = 2.5, motion_round_elongation = 1.3;
  // Where the string hangs from (manifest camera.pivot_px), when known: the
  // ball starts at rest below it, which tells it from a pink ball elsewhere.
  std::optional<cv::Point2d> pivot_px;
  // Pendulum length over the ball's radius (manifest apparatus), when known: the
  // ball is that many of its own radii from the pivot at any angle — which holds
  // for the free swing held at 84° as well as for a ball hanging at rest.
  std::optional<double> length_in_ball_radii;
  // ffmpeg's RGB to 4:2:0 conversion (the test clips') sites chroma at the
  // centre of each 2x2 block. (windbob-synth's videos are converted by
  // OpenCV's cvtColor BGR2YUV_I420, which takes each 2x2 block's top-left
  // pixel: siting (0, 0), unfiltered — measured; the calibrated centre's
  // offset absorbs the difference, the mask centroid does not.)
  ChromaSiting siting{0.5, 0.5};
};

// As JSON, key = field name (nlohmann's macros, with the serializers above).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(HsvRange, low, high)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ChromaSiting, x_px, y_px)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(
    TrackerParams, min_radius_px, max_radius_fraction, min_area_fraction, radius_tolerance,
    min_solidity, max_radial_spread_radii, max_asymmetry, blur_elongation, roi_radii,
    roi_speed_factor, roi_extra_px, max_missed_frames, coverage_weighted_centre, calibrated_centre,
    chroma_weight, calibrated_centre_min_radius_px, static_background, rim_only_max_speed_radii,
    in_flight_calibration_max_speed_px, in_flight_calibration_frames, alpha_threshold,
    max_background_luma_rms, min_coverage_fraction, max_background_alpha_rms, prior, prior_hue,
    calibration_frames, still_max_motion_px, run_sample_frames, motion_chroma_threshold,
    motion_min_solidity, motion_max_elongation, motion_round_elongation, pivot_px,
    length_in_ball_radii, siting)

inline nlohmann::json to_json(const TrackerParams& p) { return p; }

}  // namespace windbob::vision
