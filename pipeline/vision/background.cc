#include "pipeline/vision/background.h"

#include <opencv2/imgproc.hpp>

namespace windbob::vision {

void StaticBackground::init(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma,
                            ChromaSiting siting, cv::Point2d ball_px, double exclude_px,
                            const std::optional<cv::Point2d>& pivot_px) {
  luma_.release();
  alpha_.release();
  known_.release();
  if (frames.empty() || !(chroma.norm() > 0)) return;
  const cv::Rect all(0, 0, frames.front().width(), frames.front().height());
  cv::Mat luma_sum = cv::Mat::zeros(all.size(), CV_32F), alpha_sum = luma_sum.clone();
  cv::Mat luma, alpha, gated, mask;
  for (const auto& f : frames) {
    if (f.width() != all.width || f.height() != all.height) return;
    f.y.convertTo(luma, CV_32F, 1, -black_luma(f));
    chroma_alpha(f, all, chroma, gated, mask, siting, &alpha);
    luma_sum += luma;
    alpha_sum += alpha;
  }
  const double n = static_cast<double>(frames.size());
  luma_ = luma_sum / n;
  alpha_ = alpha_sum / n;
  known_ = cv::Mat(all.size(), CV_8U, cv::Scalar(255));
  const cv::Point ball(cvRound(ball_px.x), cvRound(ball_px.y));
  cv::circle(known_, ball, static_cast<int>(std::ceil(exclude_px)), cv::Scalar(0), cv::FILLED);
  if (pivot_px) cv::line(known_, cv::Point(cvRound(pivot_px->x), cvRound(pivot_px->y)), ball, cv::Scalar(0), 9);
}

bool StaticBackground::known(const cv::Rect& r) const {
  if (known_.empty() || (r & cv::Rect(0, 0, known_.cols, known_.rows)) != r) return false;
  return cv::countNonZero(known_(r)) == r.area();
}

}  // namespace windbob::vision
