#include "pipeline/vision/acquisition.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

double max_radius_px(const TrackerParams& p, const video::YuvFrame& f) {
  return p.max_radius_fraction * f.height();
}

std::optional<Acquisition> acquire_ball(const video::YuvFrame& frame, const HsvRange& range,
                                        const TrackerParams& p) {
  cv::Mat bgr, hsv, mask;
  yuv_frame_to_bgr_half(frame, bgr);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  hsv_mask(hsv, range, mask);
  const double r_min = p.min_radius_px, r_max = max_radius_px(p, frame);
  const auto blobs = find_blobs(mask, 0.5 * CV_PI * (r_min / 2) * (r_min / 2), {0, 0}, 2);
  std::optional<Acquisition> best;
  double best_score = -1e9;
  std::vector<cv::Point2d> round;
  for (const Blob& b : blobs) {
    if (b.r_minor_px < r_min || b.r_major_px > r_max || b.solidity < p.min_solidity ||
        b.elongation() > 1.3 || b.touches_edge)
      continue;
    const auto c = hough_circle(b, 0.75 * b.r_minor_px, 1.25 * b.r_major_px + 1);
    if (!c || distance_px({(*c)[0], (*c)[1]}, b.centre_px) > std::max(2.0, 0.2 * b.r_minor_px))
      continue;
    round.push_back(b.centre_px);
    double dh = std::abs(blob_hue(hsv, b, {0, 0}) - p.prior_hue);
    dh = std::min(dh, 180 - dh);
    // Round (area of the circle through the major axis), close to pink, and
    // where a ball on this string can be when the pivot is known: below it, at
    // the string's length (in the blob's own radii, so no scale is needed), or
    // else near the vertical.
    double score = b.area_px / (CV_PI * b.r_major_px * b.r_major_px) - dh / 30;
    if (p.pivot_px) {
      const cv::Point2d d = b.centre_px - *p.pivot_px;
      if (d.y <= 0)
        score -= 10;
      else if (p.length_in_ball_radii)
        score -=
            10 * std::abs(std::hypot(d.x, d.y) / (*p.length_in_ball_radii * b.r_area_px()) - 1);
      else
        score -= 5 * std::abs(std::atan2(d.x, d.y));
    }
    if (score > best_score) {
      best_score = score;
      best = Acquisition{b, {}};
    }
  }
  if (best)
    for (const auto& c : round)
      if (distance_px(c, best->ball.centre_px) > 1) best->others_px.push_back(c);
  return best;
}

}  // namespace windbob::vision
