#include "pipeline/vision/luma_outline.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pipeline/vision/blobs.h"

namespace windbob::vision {

std::optional<cv::Point2d> luma_circle_centre(const video::YuvFrame& frame, cv::Point2d c0,
                                              double r, double* radius_px) {
  const cv::Mat& Y = frame.y;
  const auto sample = [&](cv::Point2d p) {
    const int x0 = static_cast<int>(std::floor(p.x)), y0 = static_cast<int>(std::floor(p.y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= Y.cols || y0 + 1 >= Y.rows) return std::nan("");
    const double fx = p.x - x0, fy = p.y - y0;
    const uchar* a = Y.ptr<uchar>(y0);
    const uchar* b = Y.ptr<uchar>(y0 + 1);
    return (1 - fy) * ((1 - fx) * a[x0] + fx * a[x0 + 1]) +
           fy * ((1 - fx) * b[x0] + fx * b[x0 + 1]);
  };
  // Levels a little inside and outside the edge; the edge is searched between.
  const double a = std::clamp(0.15 * r, 1.0, 3.0), step = 0.25;
  const int n = std::max(24, static_cast<int>(2 * CV_PI * r / 1.5));
  std::vector<cv::Point2d> pts;
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * CV_PI * k / n;
    const cv::Point2d d(std::cos(phi), std::sin(phi));
    double in = 0, out = 0;
    for (int i = 0; i < 3; ++i) {
      in += sample(c0 + d * (r - 2 * a + 0.5 * a * i)) / 3;
      out += sample(c0 + d * (r + a + 0.5 * a * i)) / 3;
    }
    if (!(std::abs(out - in) >= 12)) continue;  // no edge (or NaN: outside the image)
    const double level = (in + out) / 2;
    double rho = r - a, prev = sample(c0 + d * rho) - level;
    for (double q = rho + step; q <= r + a + 1e-9; q += step) {
      const double v = sample(c0 + d * q) - level;
      if ((prev < 0) != (v < 0)) {
        pts.push_back(c0 + d * (q - step + step * prev / (prev - v)));
        break;
      }
      prev = v;
    }
  }
  if (static_cast<int>(pts.size()) < n / 2) return std::nullopt;
  // Least-squares circle (Gauss-Newton on |p - c| - R), outliers out after a few steps.
  cv::Point2d c = c0;
  double R = r;
  std::vector<char> use(pts.size(), 1);
  for (int it = 0; it < 10; ++it) {
    if (it == 4 || it == 7) {
      double sq = 0;
      int m = 0;
      for (size_t i = 0; i < pts.size(); ++i)
        if (use[i]) {
          const double e = distance_px(pts[i], c) - R;
          sq += e * e;
          ++m;
        }
      const double lim = std::max(0.3, 3 * std::sqrt(sq / std::max(1, m)));
      for (size_t i = 0; i < pts.size(); ++i) use[i] = std::abs(distance_px(pts[i], c) - R) <= lim;
    }
    cv::Matx33d jtj = cv::Matx33d::zeros();
    cv::Vec3d jte(0, 0, 0);
    int m = 0;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!use[i]) continue;
      const double dist = std::max(1e-6, distance_px(pts[i], c));
      const cv::Vec3d j(-(pts[i].x - c.x) / dist, -(pts[i].y - c.y) / dist, -1);
      jtj += j * j.t();
      jte += j * (dist - R);
      ++m;
    }
    if (m < n / 2) return std::nullopt;
    cv::Vec3d delta;
    if (!cv::solve(jtj, -jte, delta, cv::DECOMP_CHOLESKY)) return std::nullopt;
    c += cv::Point2d(delta[0], delta[1]);
    R += delta[2];
  }
  if (distance_px(c, c0) > 0.3 * r + 2 || std::abs(R - r) > 0.3 * r + 2) return std::nullopt;
  if (radius_px) *radius_px = R;
  return c;
}

}  // namespace windbob::vision
