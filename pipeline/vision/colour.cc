#include "pipeline/vision/colour.h"

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

namespace {

// Rows B, G, R of [Y U V 1] -> BGR for each matrix.
cv::Matx34f yuv_to_bgr_matrix(video::YuvMatrix m) {
  float ky, bu, gu, gv, rv, y0;
  switch (m) {
    case video::YuvMatrix::kBt601Limited:
      ky = 1.164383f, bu = 2.017232f, gu = -0.391762f, gv = -0.812968f, rv = 1.596027f, y0 = 16;
      break;
    case video::YuvMatrix::kBt709Limited:
      ky = 1.164383f, bu = 2.112402f, gu = -0.213249f, gv = -0.532909f, rv = 1.792741f, y0 = 16;
      break;
    case video::YuvMatrix::kBt709Full:
      ky = 1, bu = 1.8556f, gu = -0.187324f, gv = -0.468124f, rv = 1.5748f, y0 = 0;
      break;
    case video::YuvMatrix::kBt601Full:
    default:
      ky = 1, bu = 1.772f, gu = -0.344136f, gv = -0.714136f, rv = 1.402f, y0 = 0;
      break;
  }
  return cv::Matx34f(ky, bu, 0, -ky * y0 - 128 * bu,          //
                     ky, gu, gv, -ky * y0 - 128 * (gu + gv),  //
                     ky, 0, rv, -ky * y0 - 128 * rv);
}

void convert(const cv::Mat& y, const cv::Mat& u, const cv::Mat& v, video::YuvMatrix m,
             cv::Mat& bgr) {
  cv::Mat yuv;
  const cv::Mat planes[3] = {y, u, v};
  cv::merge(planes, 3, yuv);
  cv::transform(yuv, bgr, yuv_to_bgr_matrix(m));
}

}  // namespace

namespace {
// U and V of roi (luma pixels) at full resolution, bilinear, respecting siting.
void upsample_chroma(const video::YuvFrame& f, const cv::Rect& roi, ChromaSiting siting, cv::Mat& u,
                     cv::Mat& v) {
  if (f.chroma_shift_x == 0 && f.chroma_shift_y == 0) {
    u = f.u(roi);
    v = f.v(roi);
    return;
  }
  const double sx = 1 << f.chroma_shift_x, sy = 1 << f.chroma_shift_y;
  const double ox = f.chroma_shift_x ? siting.x_px : 0, oy = f.chroma_shift_y ? siting.y_px : 0;
  // Chroma samples covering the roi plus one on each side for interpolation.
  const cv::Rect bounds(0, 0, f.u.cols, f.u.rows);
  const int cx0 = static_cast<int>(std::floor((roi.x - ox) / sx)) - 1;
  const int cy0 = static_cast<int>(std::floor((roi.y - oy) / sy)) - 1;
  const int cx1 = static_cast<int>(std::ceil((roi.br().x - ox) / sx)) + 1;
  const int cy1 = static_cast<int>(std::ceil((roi.br().y - oy) / sy)) + 1;
  const cv::Rect crect = cv::Rect(cv::Point(cx0, cy0), cv::Point(cx1 + 1, cy1 + 1)) & bounds;
  // Luma pixel (x, y) of the roi sees chroma at ((roi.x + x - ox) / sx - crect.x, …).
  const cv::Matx23d to_src(1 / sx, 0, (roi.x - ox) / sx - crect.x,  //
                           0, 1 / sy, (roi.y - oy) / sy - crect.y);
  cv::warpAffine(f.u(crect), u, to_src, roi.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  cv::warpAffine(f.v(crect), v, to_src, roi.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
}

}  // namespace

bool HsvRange::contains(const cv::Vec3b& p) const {
  const bool h_ok =
      hue_wraps() ? (p[0] >= low[0] || p[0] <= high[0]) : (p[0] >= low[0] && p[0] <= high[0]);
  return h_ok && p[1] >= low[1] && p[1] <= high[1] && p[2] >= low[2] && p[2] <= high[2];
}

void yuv_roi_to_bgr(const video::YuvFrame& f, const cv::Rect& roi, cv::Mat& bgr,
                    ChromaSiting siting) {
  const cv::Mat y = f.y(roi);
  if (f.chroma_shift_x == 0 && f.chroma_shift_y == 0) {
    convert(y, f.u(roi), f.v(roi), f.matrix, bgr);
    return;
  }
  cv::Mat u, v;
  upsample_chroma(f, roi, siting, u, v);
  convert(y, u, v, f.matrix, bgr);
}

void half_chroma(const video::YuvFrame& f, cv::Mat& u, cv::Mat& v) {
  const cv::Size half((f.y.cols + 1) / 2, (f.y.rows + 1) / 2);
  if (f.u.size() == half) {
    u = f.u;
    v = f.v;
  } else {
    cv::resize(f.u, u, half, 0, 0, cv::INTER_AREA);
    cv::resize(f.v, v, half, 0, 0, cv::INTER_AREA);
  }
}

void yuv_frame_to_bgr_half(const video::YuvFrame& f, cv::Mat& bgr) {
  cv::Mat y, u, v;
  half_chroma(f, u, v);
  cv::resize(f.y, y, u.size(), 0, 0, cv::INTER_AREA);
  convert(y, u, v, f.matrix, bgr);
}

void chroma_alpha(const video::YuvFrame& f, const cv::Rect& roi, const ChromaModel& m,
                  cv::Mat& alpha, cv::Mat& mask, ChromaSiting siting, cv::Mat* raw_alpha,
                  cv::Mat* perp_out) {
  cv::Mat u8, v8, u, v;
  upsample_chroma(f, roi, siting, u8, v8);
  const double n2 = m.du * m.du + m.dv * m.dv;
  // alpha = ((U-128) du + (V-128) dv) / |d|²; perp = ((U-128) dv - (V-128) du) / |d|.
  u8.convertTo(u, CV_32F, 1, -128);
  v8.convertTo(v, CV_32F, 1, -128);
  cv::addWeighted(u, m.du / n2, v, m.dv / n2, 0, alpha);
  cv::Mat perp;
  cv::addWeighted(u, m.dv / std::sqrt(n2), v, -m.du / std::sqrt(n2), 0, perp);
  if (raw_alpha) alpha.copyTo(*raw_alpha);
  if (perp_out) perp.copyTo(*perp_out);
  alpha.setTo(0, cv::abs(perp) > m.perp_tolerance);  // another hue: no coverage
  mask = alpha >= m.alpha_threshold;
}

double black_luma(const video::YuvFrame& f) {
  return f.matrix == video::YuvMatrix::kBt601Limited || f.matrix == video::YuvMatrix::kBt709Limited
             ? 16
             : 0;
}

ChromaModel chroma_model_from_hsv(const HsvRange& r) {
  double h = r.hue_wraps() ? (r.low[0] + r.high[0] + 180) / 2 : (r.low[0] + r.high[0]) / 2;
  if (h >= 180) h -= 180;
  const cv::Mat hsv(1, 1, CV_8UC3,
                    cv::Scalar(h, (r.low[1] + r.high[1]) / 2, (r.low[2] + r.high[2]) / 2));
  cv::Mat bgr, ycrcb;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
  const cv::Vec3b c = ycrcb.at<cv::Vec3b>(0, 0);
  ChromaModel m;
  m.du = c[2] - 128.0;
  m.dv = c[1] - 128.0;
  m.perp_tolerance = std::max(8.0, 0.4 * m.norm());
  return m;
}

ChromaModel fit_chroma_model(const std::vector<video::YuvFrame>& frames, cv::Point2d c, double r,
                             ChromaSiting siting) {
  std::vector<cv::Vec2d> samples;
  std::vector<double> lumas;
  for (const auto& f : frames) {
    const cv::Rect roi = cv::Rect(static_cast<int>(c.x - r - 2), static_cast<int>(c.y - r - 2),
                                  static_cast<int>(2 * r + 5), static_cast<int>(2 * r + 5)) &
                         cv::Rect(0, 0, f.width(), f.height());
    cv::Mat u, v;
    upsample_chroma(f, roi, siting, u, v);
    for (int y = 0; y < u.rows; ++y)
      for (int x = 0; x < u.cols; ++x) {
        const double dx = roi.x + x - c.x, dy = roi.y + y - c.y;
        if (dx * dx + dy * dy <= 0.64 * r * r) {
          samples.push_back({u.at<uchar>(y, x) - 128.0, v.at<uchar>(y, x) - 128.0});
          lumas.push_back(f.y(roi).at<uchar>(y, x) - black_luma(f));
        }
      }
  }
  ChromaModel m;
  if (samples.empty()) return m;
  std::vector<double> mag;
  for (const auto& s : samples) mag.push_back(std::hypot(s[0], s[1]));
  std::vector<double> sorted = mag;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  cv::Vec2d sum(0, 0);
  int n = 0;
  for (size_t i = 0; i < samples.size(); ++i)
    if (mag[i] >= 0.6 * median) {  // glare is nearly colourless
      sum += samples[i];
      ++n;
    }
  m.du = sum[0] / n;
  m.dv = sum[1] / n;
  double var = 0;
  for (size_t i = 0; i < samples.size(); ++i)
    if (mag[i] >= 0.6 * median) {
      const double p = (samples[i][0] * m.dv - samples[i][1] * m.du) / m.norm();
      var += p * p;
    }
  m.perp_tolerance = std::max({8.0, 4 * std::sqrt(var / n), 0.35 * m.norm()});
  std::vector<double> ratio;
  for (size_t i = 0; i < samples.size(); ++i)
    if (mag[i] >= 0.6 * median) {
      const double a = (samples[i][0] * m.du + samples[i][1] * m.dv) / (m.norm() * m.norm());
      if (a > 0.2) ratio.push_back(lumas[i] / a);
    }
  if (!ratio.empty()) {
    std::nth_element(ratio.begin(), ratio.begin() + static_cast<long>(ratio.size() / 2),
                     ratio.end());
    m.luma_per_alpha = ratio[ratio.size() / 2];
  }
  return m;
}

void hsv_mask(const cv::Mat& hsv, const HsvRange& r, cv::Mat& mask) {
  if (!r.hue_wraps()) {
    cv::inRange(hsv, cv::Scalar(r.low), cv::Scalar(r.high), mask);
    return;
  }
  cv::Mat upper;
  cv::inRange(hsv, cv::Scalar(r.low[0], r.low[1], r.low[2]), cv::Scalar(180, r.high[1], r.high[2]),
              mask);
  cv::inRange(hsv, cv::Scalar(0, r.low[1], r.low[2]), cv::Scalar(r.high[0], r.high[1], r.high[2]),
              upper);
  mask |= upper;
}

}  // namespace windbob::vision
