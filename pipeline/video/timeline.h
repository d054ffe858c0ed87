#pragma once
// The cheap pass of windbob-decode: a video's frame timeline from the container's
// packet timestamps (webcams produce variable frame rates, so t_s is not
// frame / fps), its size, frame count, codec and a checksum — without decoding
// pixels. Image sequences get a regular timeline at a given rate.

#include <string>
#include <vector>

#include "pipeline/store/runs.h"

namespace windbob::video {

struct TimelineOptions {
  double image_sequence_fps = 30;  // image files carry no timestamps
};

struct Timeline {
  store::VideoInfo info;  // fps is the mean rate of the timeline
  std::vector<store::FrameTime> frames;  // presentation order, t_s from the first frame
};

// Throws windbob::InputError naming the file for a missing, empty, truncated or
// unreadable video.
Timeline read_timeline(const std::string& path, const TimelineOptions& options = {});

// Index of the timeline frame with this pts, or -1 (binary search; frames sorted).
std::int64_t frame_index_of_pts(const std::vector<store::FrameTime>& frames, std::int64_t pts);

}  // namespace windbob::video
