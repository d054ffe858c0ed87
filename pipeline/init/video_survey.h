#pragma once
// What a video tells about itself before any manifest exists: size, frame rate
// and duration from its timeline (pipeline/video/timeline.h), and how the
// picture moves, from the luma of its first seconds at low resolution:
//   first_motion_frame  the first frame that differs from the opening frame by
//                       more than the noise (the release, the blower's start)
//   motion_fraction     the mean share of pixels that change from one frame to
//                       the next: high for a free swing, low for a ball hanging
//                       still or deflected in a steady wind

#include <cstdint>
#include <optional>
#include <string>

#include "pipeline/store/runs.h"

namespace windbob::init {

struct VideoSurvey {
  std::string path;
  store::VideoInfo info;  // width, height, fps, n_frames, duration_s, codec
  std::optional<std::int64_t> first_motion_frame;
  std::optional<double> first_motion_s;
  double motion_fraction = 0;
  double horizontal_swing_px = 0;  // spread (5–95 %) of the moving pixels' mean x, full resolution
};

struct SurveyOptions {
  double scan_s = 30;  // only the first seconds are decoded
  int analysis_width_px = 160;
};

// Throws windbob::InputError naming the file for an unreadable video.
VideoSurvey survey_video(const std::string& path, const SurveyOptions& options = {});

}  // namespace windbob::init
