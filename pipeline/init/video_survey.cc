#include "pipeline/init/video_survey.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "pipeline/video/frame_source.h"
#include "pipeline/video/timeline.h"

namespace windbob::init {

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<long>(std::lround(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}  // namespace

VideoSurvey survey_video(const std::string& path, const SurveyOptions& options) {
  VideoSurvey s;
  s.path = path;
  const video::Timeline timeline = video::read_timeline(path);
  s.info = timeline.info;

  auto source = video::open_frame_source(path);
  video::YuvFrame frame;
  cv::Mat first, previous, small, diff;
  double scale = 1;
  double threshold = -1;  // luma levels, from the noise between the first two frames
  double moving_sum = 0;
  std::int64_t n = 0;
  std::vector<double> centroid_x;
  const std::int64_t max_frames =
      timeline.info.fps > 0 ? static_cast<std::int64_t>(options.scan_s * timeline.info.fps) : 900;
  while (n < max_frames && source->next(frame)) {
    scale = static_cast<double>(options.analysis_width_px) / frame.width();
    cv::resize(frame.y, small, cv::Size(), scale, scale, cv::INTER_AREA);
    small.convertTo(small, CV_32F);
    if (first.empty()) {
      first = small.clone();
      previous = small.clone();
      ++n;
      continue;
    }
    if (threshold < 0) {
      // 5× the robust σ of a frame-to-frame difference, never below 6 levels.
      cv::absdiff(small, first, diff);
      std::vector<double> d(diff.begin<float>(), diff.end<float>());
      threshold = std::max(6.0, 5 * 1.4826 * quantile(d, 0.5));
    }
    cv::absdiff(small, first, diff);
    const int changed_from_first = cv::countNonZero(diff > threshold);
    if (!s.first_motion_frame && changed_from_first >= 2) s.first_motion_frame = frame.index;
    cv::absdiff(small, previous, diff);
    const cv::Mat moving = diff > threshold;
    const int changed = cv::countNonZero(moving);
    moving_sum += static_cast<double>(changed) / moving.total();
    if (changed >= 2) {
      const cv::Moments m = cv::moments(moving, true);
      centroid_x.push_back(m.m10 / m.m00 / scale);
    }
    previous = small.clone();
    ++n;
  }
  if (n > 1) s.motion_fraction = moving_sum / (n - 1);
  if (centroid_x.size() >= 10)
    s.horizontal_swing_px = quantile(centroid_x, 0.95) - quantile(centroid_x, 0.05);
  if (s.first_motion_frame &&
      *s.first_motion_frame < static_cast<std::int64_t>(timeline.frames.size()))
    s.first_motion_s = timeline.frames[*s.first_motion_frame].t_s;
  return s;
}

}  // namespace windbob::init
