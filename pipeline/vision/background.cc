#include "pipeline/vision/background.h"

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

void StaticBackground::init(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma,
                            ChromaSiting siting, cv::Point2d ball_px, double exclude_px,
                            const std::optional<cv::Point2d>& pivot_px) {
  luma_.release();
  alpha_.release();
  perp_.release();
  known_.release();
  if (frames.empty() || !(chroma.norm() > 0)) return;
  const cv::Rect all(0, 0, frames.front().width(), frames.front().height());
  cv::Mat luma_sum = cv::Mat::zeros(all.size(), CV_32F), alpha_sum = luma_sum.clone(), perp_sum = luma_sum.clone();
  cv::Mat luma, alpha, perp, gated, mask;
  for (const auto& f : frames) {
    if (f.width() != all.width || f.height() != all.height) return;
    f.y.convertTo(luma, CV_32F, 1, -black_luma(f));
    chroma_alpha(f, all, chroma, gated, mask, siting, &alpha, &perp);
    luma_sum += luma;
    alpha_sum += alpha;
    perp_sum += perp;
  }
  const double n = static_cast<double>(frames.size());
  luma_ = luma_sum / n;
  alpha_ = alpha_sum / n;
  perp_ = perp_sum / n;
  known_ = cv::Mat(all.size(), CV_8U, cv::Scalar(255));
  const cv::Point ball(cvRound(ball_px.x), cvRound(ball_px.y));
  cv::circle(known_, ball, static_cast<int>(std::ceil(exclude_px)), cv::Scalar(0), cv::FILLED);
  if (pivot_px) cv::line(known_, cv::Point(cvRound(pivot_px->x), cvRound(pivot_px->y)), ball, cv::Scalar(0), 9);
}

void StaticBackground::unmix(const cv::Rect& r, const cv::Mat& raw_alpha, cv::Mat& alpha, cv::Mat& mask,
                             double threshold) const {
  if (known_.empty() || (r & cv::Rect(0, 0, known_.cols, known_.rows)) != r) return;
  const cv::Mat kn = known_(r), ab = alpha_(r);
  for (int y = 0; y < r.height; ++y) {
    const uchar* kp = kn.ptr<uchar>(y);
    const float* bp = ab.ptr<float>(y);
    const float* rp = raw_alpha.ptr<float>(y);
    float* ap = alpha.ptr<float>(y);
    uchar* mp = mask.ptr<uchar>(y);
    for (int x = 0; x < r.width; ++x) {
      // alpha = c + (1 - c) aB for a pixel the ball covers by c; a pixel of
      // another hue (gated to 0) stays so.
      if (!kp[x] || ap[x] == 0 || 1 - bp[x] < 0.3f) continue;
      ap[x] = (rp[x] - bp[x]) / (1 - bp[x]);
      mp[x] = ap[x] >= threshold ? 255 : 0;
    }
  }
}

bool StaticBackground::known(const cv::Rect& r) const {
  if (known_.empty() || (r & cv::Rect(0, 0, known_.cols, known_.rows)) != r) return false;
  return cv::countNonZero(known_(r)) == r.area();
}

}  // namespace windbob::vision
