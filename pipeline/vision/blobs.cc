#include "pipeline/vision/blobs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

std::vector<Blob> find_blobs(const cv::Mat& mask, double min_area_px, cv::Point2d offset,
                             double scale) {
  static const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  cv::Mat closed, labels, stats, centroids;
  cv::morphologyEx(mask, closed, cv::MORPH_CLOSE, kernel);
  const int n = cv::connectedComponentsWithStats(closed, labels, stats, centroids, 8, CV_32S);
  std::vector<Blob> out;
  const auto to_image = [&](double x, double y) {
    return cv::Point2d(offset.x + scale * x + (scale - 1) / 2,
                       offset.y + scale * y + (scale - 1) / 2);
  };
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area_px) continue;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    cv::Mat comp = labels(box) == i;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(comp, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    if (contours.empty()) continue;
    size_t best = 0;
    for (size_t k = 1; k < contours.size(); ++k)
      if (contours[k].size() > contours[best].size()) best = k;
    Blob b;
    b.filled = cv::Mat::zeros(box.size(), CV_8UC1);
    cv::drawContours(b.filled, contours, static_cast<int>(best), cv::Scalar(255), cv::FILLED);
    const cv::Moments m = cv::moments(b.filled, true);
    if (m.m00 <= 0) continue;
    b.scale = scale;
    b.area_px = m.m00 * scale * scale;
    b.mask_area_px = b.area_px;
    b.centre_px = to_image(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
    const double a = m.mu20 / m.m00, c = m.mu02 / m.m00, bxy = m.mu11 / m.m00;
    const double mid = (a + c) / 2,
                 dev = std::sqrt(std::max(0.0, (a - c) * (a - c) / 4 + bxy * bxy));
    // A uniform disc of radius r has variance r²/4 along every axis; 1/12 is
    // the variance a pixel adds by itself.
    b.r_major_px = 2 * std::sqrt(std::max(0.0, mid + dev - 1.0 / 12)) * scale;
    b.r_minor_px = 2 * std::sqrt(std::max(0.0, mid - dev - 1.0 / 12)) * scale;
    std::vector<cv::Point> hull;
    cv::convexHull(contours[best], hull);
    const double hull_area = cv::contourArea(hull);
    b.solidity = hull_area > 0 ? std::min(1.0, cv::contourArea(contours[best]) / hull_area) : 0;
    b.bbox = cv::Rect(static_cast<int>(std::lround(offset.x + scale * box.x)),
                      static_cast<int>(std::lround(offset.y + scale * box.y)),
                      static_cast<int>(std::ceil(box.width * scale)),
                      static_cast<int>(std::ceil(box.height * scale)));
    b.touches_edge = box.x == 0 || box.y == 0 || box.br().x == mask.cols || box.br().y == mask.rows;
    out.push_back(std::move(b));
  }
  return out;
}

std::optional<cv::Vec3d> hough_circle(const Blob& blob, double r_min_px, double r_max_px) {
  const double s = blob.scale;
  const int pad = static_cast<int>(std::ceil(r_max_px / s)) + 4;
  cv::Mat img;
  cv::copyMakeBorder(blob.filled, img, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::GaussianBlur(img, img, {5, 5}, 1.2);
  std::vector<cv::Vec3f> circles;
  // Classic gradient method: the accumulator must collect votes from about a
  // third of the smallest circle's circumference.
  const int r_min = std::max(1, static_cast<int>(std::floor(r_min_px / s)));
  cv::HoughCircles(img, circles, cv::HOUGH_GRADIENT, 1.0, std::max(4.0, 2 * r_max_px / s), 100,
                   std::max(6.0, 0.3 * 2 * CV_PI * r_min), r_min,
                   static_cast<int>(std::ceil(r_max_px / s)));
  if (circles.empty()) return std::nullopt;
  const cv::Vec3f c = circles.front();
  // Back to image coordinates: undo the padding and the bbox offset.
  const double mx = c[0] - pad, my = c[1] - pad;  // mask pixels relative to bbox
  const double x0 = blob.bbox.x + (s - 1) / 2, y0 = blob.bbox.y + (s - 1) / 2;
  return cv::Vec3d(x0 + s * mx, y0 + s * my, s * c[2]);
}

double blob_hue(const cv::Mat& hsv_half, const Blob& b, cv::Point2d offset) {
  double sx = 0, sy = 0;
  const cv::Rect box(static_cast<int>((b.bbox.x - offset.x) / b.scale),
                     static_cast<int>((b.bbox.y - offset.y) / b.scale), b.filled.cols,
                     b.filled.rows);
  for (int y = 0; y < b.filled.rows; ++y)
    for (int x = 0; x < b.filled.cols; ++x) {
      if (!b.filled.at<uchar>(y, x)) continue;
      const int hy = box.y + y, hx = box.x + x;
      if (hy < 0 || hx < 0 || hy >= hsv_half.rows || hx >= hsv_half.cols) continue;
      const double h = hsv_half.at<cv::Vec3b>(hy, hx)[0] * CV_PI / 90;
      sx += std::cos(h);
      sy += std::sin(h);
    }
  double h = std::atan2(sy, sx) * 90 / CV_PI;
  return h < 0 ? h + 180 : h;
}

double radial_spread_px(const Blob& b) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(b.filled.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return 1e9;
  const auto& c =
      *std::max_element(contours.begin(), contours.end(),
                        [](const auto& a, const auto& z) { return a.size() < z.size(); });
  std::vector<double> d;
  for (const auto& p : c)
    d.push_back(std::hypot(b.bbox.x + p.x * b.scale - b.centre_px.x,
                           b.bbox.y + p.y * b.scale - b.centre_px.y));
  double mean = 0, sq = 0;
  for (double v : d) mean += v;
  mean /= d.size();
  for (double v : d) sq += (v - mean) * (v - mean);
  return std::sqrt(sq / d.size());
}

double asymmetry(const Blob& b) {
  const int pad = 3;
  cv::Mat m;
  cv::copyMakeBorder(b.filled, m, pad, pad, pad, pad, cv::BORDER_CONSTANT, cv::Scalar(0));
  const double cx = (b.centre_px.x - b.bbox.x - (b.scale - 1) / 2) / b.scale + pad;
  const double cy = (b.centre_px.y - b.bbox.y - (b.scale - 1) / 2) / b.scale + pad;
  // p -> 2c - p.
  const cv::Matx23d turn(-1, 0, 2 * cx, 0, -1, 2 * cy);
  cv::Mat turned;
  cv::warpAffine(m, turned, turn, m.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat a = m > 127, t = turned > 127;
  const double area = cv::countNonZero(a);
  return area > 0 ? cv::countNonZero(a ^ t) / (2 * area) : 1;
}

}  // namespace windbob::vision
