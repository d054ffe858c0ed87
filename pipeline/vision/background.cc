#include "pipeline/vision/background.h"

#include <opencv2/imgproc.hpp>

#include "pipeline/vision/temporal_median.h"

namespace windbob::vision {

namespace {

// The mean of one plane over the frames, rounded to 8 bits (the frames' noise
// averaged down well below a level; the rounding adds 0.3 of one).
cv::Mat mean_plane(const std::vector<video::YuvFrame>& frames, cv::Mat video::YuvFrame::*plane) {
  cv::Mat sum = cv::Mat::zeros((frames.front().*plane).size(), CV_16U);
  for (const auto& f : frames) cv::add(sum, f.*plane, sum, cv::noArray(), CV_16U);
  cv::Mat mean;
  sum.convertTo(mean, CV_8U, 1.0 / static_cast<double>(frames.size()));
  return mean;
}

}  // namespace

void StaticBackground::init(const std::vector<video::YuvFrame>& frames, const ChromaModel& chroma,
                            ChromaSiting siting, cv::Point2d ball_px, double exclude_px,
                            const std::optional<cv::Point2d>& pivot_px) {
  known_.release();
  tinted_.release();
  if (frames.empty() || frames.size() > 255) return;
  const video::YuvFrame& first = frames.front();
  for (const auto& f : frames)
    if (f.y.size() != first.y.size() || f.u.size() != first.u.size()) return;
  mean_ = first;
  mean_.y = mean_plane(frames, &video::YuvFrame::y);
  mean_.u = mean_plane(frames, &video::YuvFrame::u);
  mean_.v = mean_plane(frames, &video::YuvFrame::v);
  known_ = cv::Mat(first.y.size(), CV_8U, cv::Scalar(255));
  const cv::Point ball(cvRound(ball_px.x), cvRound(ball_px.y));
  cv::circle(known_, ball, static_cast<int>(std::ceil(exclude_px)), cv::Scalar(0), cv::FILLED);
  if (pivot_px)
    cv::line(known_, cv::Point(cvRound(pivot_px->x), cvRound(pivot_px->y)), ball, cv::Scalar(0), 9);
  finish(chroma, siting);
}

void StaticBackground::init_moving(const std::vector<video::YuvFrame>& frames,
                                   const ChromaModel& chroma, ChromaSiting siting,
                                   const std::vector<std::optional<cv::Point2d>>& ball_px,
                                   double exclude_px, const std::optional<cv::Point2d>& pivot_px) {
  known_.release();
  tinted_.release();
  if (frames.empty() || ball_px.size() != frames.size()) return;
  const video::YuvFrame& first = frames.front();
  for (const auto& f : frames)
    if (f.y.size() != first.y.size() || f.u.size() != first.u.size()) return;
  // Each frame's ball (and string) left out, at luma and at chroma resolution;
  // a frame whose ball was not found is left out whole (it may be anywhere).
  std::vector<cv::Mat> y, u, v, ex_y, ex_c;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (!ball_px[k]) continue;
    const video::YuvFrame& f = frames[k];
    y.push_back(f.y);
    u.push_back(f.u);
    v.push_back(f.v);
    cv::Mat ey(f.y.size(), CV_8U, cv::Scalar(0));
    const cv::Point ball(cvRound(ball_px[k]->x), cvRound(ball_px[k]->y));
    cv::circle(ey, ball, static_cast<int>(std::ceil(exclude_px)), cv::Scalar(255), cv::FILLED);
    if (pivot_px)
      cv::line(ey, cv::Point(cvRound(pivot_px->x), cvRound(pivot_px->y)), ball, cv::Scalar(255), 9);
    cv::Mat ec;
    cv::resize(ey, ec, f.u.size(), 0, 0, cv::INTER_AREA);
    ex_c.push_back(ec > 0);
    ex_y.push_back(std::move(ey));
  }
  // Seen without the ball in a third of the frames (and at least 3): its
  // median is the scene's, even where the ball hangs still much of the time.
  const int min_samples = std::max(3, static_cast<int>(y.size()) / 3);
  if (static_cast<int>(y.size()) < min_samples) return;
  cv::Mat known_y, known_c;
  mean_ = first;
  mean_.y = temporal_median(y, ex_y, min_samples, &known_y);
  mean_.u = temporal_median(u, ex_c, min_samples, &known_c);
  mean_.v = temporal_median(v, ex_c, min_samples, nullptr);
  cv::Mat known_c_full;
  cv::resize(known_c, known_c_full, known_y.size(), 0, 0, cv::INTER_NEAREST);
  known_ = known_y & known_c_full;
  finish(chroma, siting);
}

void StaticBackground::finish(const ChromaModel& chroma, ChromaSiting siting) {
  // The scene's chroma coverage and perp at full resolution, once, in 16-bit
  // fixed point (a tenth of the memory of float planes, whose page faults
  // would cost more than the whole run's tracking), in strips for the same
  // reason.
  alpha_q_.create(known_.size(), CV_16S);
  perp_q_.create(known_.size(), CV_16S);
  tinted_.create(known_.size(), CV_8U);
  cv::Mat alpha, perp;
  for (int y0 = 0; y0 < known_.rows; y0 += 64) {
    const cv::Rect strip(0, y0, known_.cols, std::min(64, known_.rows - y0));
    chroma_alpha(mean_, strip, chroma, gated_, mask_, siting, &alpha, &perp);
    alpha.convertTo(alpha_q_(strip), CV_16S, kAlphaScale);
    perp.convertTo(perp_q_(strip), CV_16S, kPerpScale);
    // Most of a scene (a wall) has next to none of the ball's chroma: there
    // the mask needs no unmixing.
    cv::Mat t = tinted_(strip);
    cv::compare(cv::abs(alpha), 0.08, t, cv::CMP_GT);
    t &= known_(strip);
  }
  gated_.release();
  mask_.release();
}

bool StaticBackground::known(const cv::Rect& r) const {
  if (known_.empty() || (r & cv::Rect(0, 0, known_.cols, known_.rows)) != r) return false;
  return cv::countNonZero(known_(r)) == r.area();
}

void StaticBackground::at(const cv::Rect& r, cv::Mat& luma, cv::Mat& alpha, cv::Mat& perp) const {
  mean_.y(r).convertTo(luma, CV_32F, 1, -black_luma(mean_));
  alpha_q_(r).convertTo(alpha, CV_32F, 1.0 / kAlphaScale);
  perp_q_(r).convertTo(perp, CV_32F, 1.0 / kPerpScale);
}

void StaticBackground::unmix(const cv::Rect& r, double alpha_threshold, const cv::Mat& raw_alpha,
                             cv::Mat& alpha, cv::Mat& mask) const {
  if (known_.empty() || (r & cv::Rect(0, 0, known_.cols, known_.rows)) != r) return;
  if (cv::countNonZero(tinted_(r)) == 0) return;
  alpha_q_(r).convertTo(alpha_, CV_32F, 1.0 / kAlphaScale);
  const cv::Mat kn = known_(r);
  const float threshold = static_cast<float>(alpha_threshold);
  for (int y = 0; y < r.height; ++y) {
    const uchar* kp = kn.ptr<uchar>(y);
    const float* bp = alpha_.ptr<float>(y);
    const float* rp = raw_alpha.ptr<float>(y);
    float* ap = alpha.ptr<float>(y);
    uchar* mp = mask.ptr<uchar>(y);
    for (int x = 0; x < r.width; ++x) {
      // alpha = c + (1 - c) aB for a pixel the ball covers by c.
      if (!kp[x] || ap[x] == 0 || 1 - bp[x] < 0.3f) continue;
      ap[x] = (rp[x] - bp[x]) / (1 - bp[x]);
      mp[x] = ap[x] >= threshold ? 255 : 0;
    }
  }
}

}  // namespace windbob::vision
