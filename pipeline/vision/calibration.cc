#include "pipeline/vision/calibration.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "pipeline/vision/tracker.h"

namespace windbob::vision {

std::optional<HsvFit> fit_hsv_range(const std::vector<cv::Vec3b>& pixels) {
  std::vector<double> hue_x, hue_y, sat, val;
  for (const cv::Vec3b& v : pixels) {
    hue_x.push_back(std::cos(v[0] * CV_PI / 90));
    hue_y.push_back(std::sin(v[0] * CV_PI / 90));
    sat.push_back(v[1]);
    val.push_back(v[2]);
  }
  if (sat.size() < 10) return std::nullopt;
  const auto quantile = [](std::vector<double> v, double q) {
    const size_t k = static_cast<size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
    return v[k];
  };
  const double s_median = quantile(sat, 0.5);
  // Glare is white (low saturation): it is filled as a hole, not fitted.
  double cx = 0, cy = 0;
  std::vector<double> s_kept, v_kept, hues;
  for (size_t i = 0; i < sat.size(); ++i) {
    if (sat[i] < 0.6 * s_median) continue;
    cx += hue_x[i];
    cy += hue_y[i];
    s_kept.push_back(sat[i]);
    v_kept.push_back(val[i]);
    hues.push_back(std::atan2(hue_y[i], hue_x[i]));
  }
  const double h_mean = std::atan2(cy, cx);
  double var = 0;
  for (double h : hues) {
    double d = std::remainder(h - h_mean, 2 * CV_PI);
    var += d * d;
  }
  const double h_sigma = std::sqrt(var / std::max<size_t>(1, hues.size())) * 90 / CV_PI;
  double h = h_mean * 90 / CV_PI;
  if (h < 0) h += 180;
  const double dh = std::clamp(3 * h_sigma, 8.0, 20.0);
  HsvFit c;
  c.range.low = {std::fmod(h - dh + 180, 180), std::max(40.0, 0.6 * quantile(s_kept, 0.5)),
                 std::max(40.0, 0.5 * quantile(v_kept, 0.02))};
  c.range.high = {std::fmod(h + dh, 180), 255, 255};
  c.n_pixels = static_cast<int>(s_kept.size());
  return c;
}

std::optional<ColourCalibration> calibrate_colour(const std::vector<video::YuvFrame>& frames,
                                                  const TrackerParams& p) {
  if (frames.empty()) return std::nullopt;
  const auto acq = acquire_ball(frames.front(), p.prior, p);
  if (!acq) return std::nullopt;
  const Blob& ball = acq->ball;
  const double r = 0.5 * (ball.r_minor_px + ball.r_major_px);
  // The ball's interior pixels in each still frame (0.8 r keeps clear of the
  // anti-aliased edge).
  std::vector<cv::Vec3b> pixels;
  cv::Mat bgr, hsv;
  for (const auto& f : frames) {
    const cv::Rect roi = cv::Rect(static_cast<int>(ball.centre_px.x - r - 2),
                                  static_cast<int>(ball.centre_px.y - r - 2),
                                  static_cast<int>(2 * r + 5), static_cast<int>(2 * r + 5)) &
                         cv::Rect(0, 0, f.width(), f.height());
    yuv_roi_to_bgr(f, roi, bgr, p.siting);
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    for (int y = 0; y < hsv.rows; ++y)
      for (int x = 0; x < hsv.cols; ++x) {
        const double dx = roi.x + x - ball.centre_px.x, dy = roi.y + y - ball.centre_px.y;
        if (dx * dx + dy * dy > 0.64 * r * r) continue;
        pixels.push_back(hsv.at<cv::Vec3b>(y, x));
      }
  }
  const auto fit = fit_hsv_range(pixels);
  if (!fit) return std::nullopt;
  ColourCalibration c;
  c.range = fit->range;
  c.centre_px = ball.centre_px;
  c.radius_px = ball.r_area_px();
  c.distractors_px = acq->others_px;
  c.n_pixels = fit->n_pixels;
  return c;
}

}  // namespace windbob::vision
