#include "pipeline/vision/tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "pipeline/vision/coverage_centre.h"

namespace windbob::vision {

BallTracker::BallTracker(const HsvRange& range, const ChromaModel& chroma,
                         const TrackerParams& params)
    : range_(range), chroma_(chroma), params_(params), centre_(chroma, params) {}

void BallTracker::seed(std::int64_t frame, cv::Point2d centre, double radius,
                       std::vector<cv::Point2d> distractors) {
  history_ = {{frame - 1, centre}};
  radius_px_ = radius;
  distractors_ = std::move(distractors);
  missed_ = 0;
}

std::optional<cv::Point2d> BallTracker::predict(std::int64_t frame, double* speed) const {
  *speed = 0;
  if (history_.empty()) return std::nullopt;
  const size_t n = history_.size();
  const Seen& a = history_[n - 1];
  if (n == 1 || frame - history_[n - 2].frame > 6) return a.centre;
  const Seen& b = history_[n - 2];
  *speed = distance_px(a.centre, b.centre) / static_cast<double>(a.frame - b.frame);
  const double t = static_cast<double>(frame);
  if (n >= 3 && b.frame - history_[n - 3].frame <= 6) {
    // Quadratic through the last three (Lagrange): the pendulum accelerates.
    const Seen& c = history_[n - 3];
    const double ta = a.frame, tb = b.frame, tc = c.frame;
    const double la = (t - tb) * (t - tc) / ((ta - tb) * (ta - tc));
    const double lb = (t - ta) * (t - tc) / ((tb - ta) * (tb - tc));
    const double lc = (t - ta) * (t - tb) / ((tc - ta) * (tc - tb));
    return a.centre * la + b.centre * lb + c.centre * lc;
  }
  const double k = (t - a.frame) / static_cast<double>(a.frame - b.frame);
  return a.centre + (a.centre - b.centre) * k;
}

bool BallTracker::near_distractor(cv::Point2d p) const {
  for (const auto& d : distractors_)
    if (distance_px(p, d) < std::max(3.0, 0.5 * radius_px_)) return true;
  return false;
}

BallTracker::Found BallTracker::judge(const Blob& b, const video::YuvFrame& frame,
                                      double speed) const {
  Found f;
  f.blob = b;
  const double r = radius_px_ > 0 ? radius_px_ : b.r_minor_px;
  const cv::Rect image(0, 0, frame.width(), frame.height());
  // Part of the ball outside the image: its centroid is not the centre.
  if (b.bbox.x <= 0 || b.bbox.y <= 0 || b.bbox.br().x >= image.width ||
      b.bbox.br().y >= image.height) {
    f.kind = Found::kPartial;
    return f;
  }
  if (b.solidity < (speed > 0.5 * r ? 0.75 : params_.min_solidity)) {
    f.kind = Found::kRejected;
    return f;
  }
  const double full_area = CV_PI * r * r;
  // A small ball's measured radius is noisier (whole pixels at its edge).
  const double tol = std::max(params_.radius_tolerance, 1.0 / r);
  // Blur stretches the ball by at most the distance travelled in a frame.
  const double max_area = full_area + 2 * r * (1.5 * last_speed_ + 2 * r);
  if (b.area_px > max_area || b.r_minor_px > r * (1 + 2 * tol)) {
    f.kind = Found::kRejected;  // merged with something ball-coloured
    return f;
  }
  // Motion blur spreads the ball thin: its strongly covered core shrinks.
  // (Then the total coverage, checked after refinement, decides.)
  const bool blurred = b.elongation() >= params_.blur_elongation || speed > 0.5 * r;
  const double min_area = blurred ? 0.3 : params_.min_area_fraction;
  const double min_r = blurred ? 0.5 : 1 - tol;
  if (b.area_px < min_area * full_area || b.r_minor_px < min_r * r ||
      b.r_minor_px > (1 + (blurred ? 2 : 1) * tol) * r) {
    f.kind = Found::kPartial;
    return f;
  }
  if (!blurred && asymmetry(b) > params_.max_asymmetry) {
    f.kind = Found::kPartial;
    return f;
  }
  // (Less than blur_elongation of blur still makes the outline an ellipse,
  // whose radial spread is about 0.35 of its axes' difference.)
  if (!blurred && radial_spread_px(b) > std::max(0.6, params_.max_radial_spread_radii * r) +
                                            0.35 * (b.r_major_px - b.r_minor_px)) {
    f.kind = Found::kPartial;  // the outline is not a circle: partly hidden
    return f;
  }
  f.kind = Found::kBall;
  return f;
}

BallTracker::Found BallTracker::search_roi(const video::YuvFrame& frame, cv::Rect roi,
                                           cv::Point2d predicted, bool may_grow) {
  const cv::Rect image(0, 0, frame.width(), frame.height());
  roi &= image;
  Found none;
  if (roi.width < 3 || roi.height < 3) return none;
  chroma_alpha(frame, roi, chroma_, alpha_, mask_, params_.siting, &raw_alpha_);
  // A background with some of the ball's chroma (brown, purple) would widen
  // the mask on its side.
  if (params_.static_background)
    background_.unmix(roi, chroma_.alpha_threshold, raw_alpha_, alpha_, mask_);
  const double r = radius_px_ > 0 ? radius_px_ : params_.min_radius_px;
  auto blobs = find_blobs(mask_, 0.25 * CV_PI * r * r,
                          {static_cast<double>(roi.x), static_cast<double>(roi.y)}, 1);
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (near_distractor(b.centre_px)) continue;
    if (!best || distance_px(b.centre_px, predicted) < distance_px(best->centre_px, predicted))
      best = &b;
  }
  if (!best) return none;
  // Cut by the region's edge (not the image's): look again with room around it.
  const bool at_roi_edge = best->touches_edge;
  if (at_roi_edge && may_grow) {
    const int m = static_cast<int>(std::ceil(2 * r)) + 4;
    const cv::Rect grown(best->bbox.x - m, best->bbox.y - m, best->bbox.width + 2 * m,
                         best->bbox.height + 2 * m);
    return search_roi(frame, grown | roi, best->centre_px, false);
  }
  // How fast the ball moves: from the track, or from this blob's jump (a
  // release from rest has no track speed yet).
  double speed = last_speed_;
  if (!history_.empty())
    speed = std::max(speed, distance_px(best->centre_px, history_.back().centre) /
                                std::max<std::int64_t>(1, frame.index - history_.back().frame));
  Found f = judge(*best, frame, speed);
  if (f.kind == Found::kBall && !in_calibration_)
    centre_.calibrate_in_flight(frame, *best, speed, radius_px_, background_);
  if (f.kind == Found::kBall && !params_.coverage_weighted_centre && centre_.calibrated()) {
    const WeightedCentre::Result c = centre_.centre(frame, *best, speed, radius_px_, background_);
    if (c.centre_px) {
      f.blob.centre_px = *c.centre_px;
      f.blob.centre_sigma_px = c.sigma_px;
    }
    if (c.ring_disturbed) f.kind = Found::kPartial;
  }
  if (f.kind == Found::kBall && params_.coverage_weighted_centre) {
    f.blob =
        coverage_centre(*best, roi, frame, speed, {alpha_, raw_alpha_, mask_}, chroma_, params_);
    // Motion blur spreads the ball's coverage but keeps its total: less than
    // π r² means part of it is hidden, more that something else joined it.
    if (f.blob.coverage_area && radius_px_ > 0) {
      const double full = CV_PI * radius_px_ * radius_px_;
      if (f.blob.area_px < params_.min_coverage_fraction * full) f.kind = Found::kPartial;
      if (f.blob.area_px > (2 - params_.min_coverage_fraction) * full) f.kind = Found::kRejected;
    } else if (asymmetry(*best) > params_.max_asymmetry) {
      f.kind = Found::kPartial;  // no coverage model here: the mask's shape must do
    }
  }
  return f;
}

bool BallTracker::calibrate_centre(const std::vector<video::YuvFrame>& frames) {
  centre_.reset();
  if (!params_.calibrated_centre || params_.coverage_weighted_centre || history_.empty() ||
      radius_px_ < params_.calibrated_centre_min_radius_px)
    return false;
  // The ball in each still frame, found as in tracking (but not calibrating in
  // flight meanwhile).
  in_calibration_ = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{in_calibration_};
  const cv::Point2d c0 = history_.back().centre;
  std::vector<std::optional<Blob>> balls;
  for (const auto& f : frames) {
    const double half = 2 * radius_px_ + 8;
    const cv::Rect roi(static_cast<int>(std::floor(c0.x - half)),
                       static_cast<int>(std::floor(c0.y - half)),
                       static_cast<int>(std::ceil(2 * half)) + 1,
                       static_cast<int>(std::ceil(2 * half)) + 1);
    const Found found = search_roi(f, roi, c0, true);
    balls.push_back(found.kind == Found::kBall ? std::optional<Blob>(found.blob) : std::nullopt);
  }
  return centre_.calibrate(frames, balls, radius_px_, background_);
}

bool BallTracker::learn_background(const std::vector<video::YuvFrame>& frames) {
  if (!params_.static_background || history_.empty() || radius_px_ <= 0) return false;
  // The still ball and a margin for compression's ringing around it are left
  // out, and its string when the pivot is known.
  background_.init(frames, chroma_, params_.siting, history_.back().centre, 1.2 * radius_px_ + 6,
                   params_.pivot_px);
  return !background_.empty();
}

bool BallTracker::learn_background_moving(const std::vector<video::YuvFrame>& frames,
                                          const std::vector<std::optional<cv::Point2d>>& ball_px) {
  if (!params_.static_background || radius_px_ <= 0) return false;
  // A wider margin than for a still ball: a moving one is blurred along its path.
  background_.init_moving(frames, chroma_, params_.siting, ball_px, 2 * radius_px_ + 6,
                          params_.pivot_px);
  return !background_.empty();
}

store::Detection BallTracker::accept(std::int64_t frame, const Blob& b) {
  store::Detection d;
  d.status = "ok";
  d.cx_px = b.centre_px.x;
  d.cy_px = b.centre_px.y;
  d.sigma_px = b.centre_sigma_px;
  const bool blurred = b.elongation() >= params_.blur_elongation;
  d.radius_px = blurred ? b.r_minor_px : std::sqrt(b.mask_area_px / CV_PI);
  if (radius_px_ <= 0) {
    radius_px_ = *d.radius_px;
  } else if (!blurred) {
    radius_px_ += 0.1 * (*d.radius_px - radius_px_);  // slow: the ball's size barely changes
  }
  const double fill = b.mask_area_px / (CV_PI * radius_px_ * radius_px_);
  d.score = std::clamp((1 - std::abs(1 - fill)) * b.solidity, 0.0, 1.0);
  if (!history_.empty())
    last_speed_ = distance_px(b.centre_px, history_.back().centre) /
                  std::max<std::int64_t>(1, frame - history_.back().frame);
  history_.push_back({frame, b.centre_px});
  if (history_.size() > 3) history_.erase(history_.begin());
  missed_ = 0;
  return d;
}

store::Detection BallTracker::process(const video::YuvFrame& frame) {
  const cv::Rect image(0, 0, frame.width(), frame.height());
  double speed = 0;
  const auto predicted = predict(frame.index, &speed);
  if (predicted) {
    last_speed_ = std::max(last_speed_, 0.0);
    const double half = params_.roi_radii * radius_px_ * (1 + 0.25 * missed_) +
                        params_.roi_speed_factor * std::max(speed, last_speed_) * (1 + missed_) +
                        params_.roi_extra_px * (1 + missed_);
    const cv::Rect roi(static_cast<int>(std::floor(predicted->x - half)),
                       static_cast<int>(std::floor(predicted->y - half)),
                       static_cast<int>(std::ceil(2 * half)) + 1,
                       static_cast<int>(std::ceil(2 * half)) + 1);
    const Found f = search_roi(frame, roi, *predicted, true);
    if (f.kind == Found::kBall) return accept(frame.index, f.blob);
    // Not a credible ball near the prediction: say why, unless this has gone on
    // for a few frames (then it may be something else there: search everywhere).
    if (f.kind != Found::kNothing && missed_ < 2) {
      if (++missed_ > params_.max_missed_frames) history_.clear();
      store::Detection d;
      d.status = f.kind == Found::kRejected ? "rejected" : "occluded";
      if (f.kind == Found::kPartial && (f.blob.bbox & image) != f.blob.bbox) d.status = "lost";
      return d;
    }
  }
  // Nothing near the prediction: search the whole frame, nearest credible first.
  ++full_searches_;
  cv::Mat bgr, hsv, mask;
  yuv_frame_to_bgr_half(frame, bgr);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  hsv_mask(hsv, range_, mask);
  const double r = radius_px_ > 0 ? radius_px_ : params_.min_radius_px;
  auto blobs = find_blobs(mask, 0.3 * CV_PI * (r / 2) * (r / 2), {0, 0}, 2);
  const bool tracking = predicted && missed_ < params_.max_missed_frames;
  std::vector<const Blob*> order;
  for (const Blob& b : blobs) {
    if (near_distractor(b.centre_px)) continue;
    if (radius_px_ > 0 && (b.r_minor_px < 0.6 * radius_px_ || b.r_minor_px > 1.5 * radius_px_))
      continue;
    if (radius_px_ <= 0 &&
        (b.r_minor_px < params_.min_radius_px || b.r_major_px > max_radius_px(params_, frame)))
      continue;
    if (tracking) {
      const double gate = 4 * radius_px_ + 2 * std::max(speed, last_speed_) * (missed_ + 1) + 20;
      if (distance_px(b.centre_px, *predicted) > gate) continue;
    }
    order.push_back(&b);
  }
  const cv::Point2d ref =
      predicted ? *predicted : cv::Point2d(frame.width() / 2.0, frame.height() / 2.0);
  std::sort(order.begin(), order.end(), [&](const Blob* a, const Blob* b) {
    return distance_px(a->centre_px, ref) < distance_px(b->centre_px, ref);
  });
  for (const Blob* b : order) {
    const double m = 1.5 * std::max(r, b->r_minor_px) + 6;
    const cv::Rect roi(static_cast<int>(b->bbox.x - m), static_cast<int>(b->bbox.y - m),
                       static_cast<int>(b->bbox.width + 2 * m),
                       static_cast<int>(b->bbox.height + 2 * m));
    const Found f = search_roi(frame, roi, b->centre_px, true);
    if (f.kind == Found::kBall) {
      if (!tracking) history_.clear();  // a new track: old motion says nothing
      return accept(frame.index, f.blob);
    }
  }
  ++missed_;
  if (missed_ > params_.max_missed_frames) history_.clear();
  store::Detection d;
  const bool expected_inside = predicted && missed_ <= params_.max_missed_frames &&
                               predicted->x - radius_px_ >= 0 && predicted->y - radius_px_ >= 0 &&
                               predicted->x + radius_px_ < frame.width() &&
                               predicted->y + radius_px_ < frame.height();
  d.status = expected_inside ? "occluded" : "lost";
  return d;
}

}  // namespace windbob::vision