#pragma once
// The cheap pass of windbob-decode: a video's frame timeline as a player shows
// it, from the container's packet timestamps and without decoding pixels.
//
// - Presented frames only. An MP4 trimmed in an editor keeps the packets it
//   needs to decode from the previous keyframe (and past the cut at the end)
//   and says in its edit list which to show; libavformat marks the others
//   AV_PKT_FLAG_DISCARD and libavcodec never returns their frames, so they are
//   not in the timeline either (they still count for the checksum and for the
//   truncation check against the container's sample count).
// - Frame k is the k-th presented frame in presentation (pts) order; B-frames
//   arrive in decode order and are sorted.
// - t_s is seconds from the first presented frame (t = 0 there, whatever its
//   stream pts: an edit-list offset or a stream start time is not a gap in the
//   recording). The raw pts stays in FrameTime::pts; tracking matches decoded
//   frames by it.
// - Webcams and phones record variable frame rates, so t_s is not frame / fps;
//   fps is the mean presented rate, (frames - 1) / (last t_s).
// - Width and height are as shown: a portrait phone video stored landscape with
//   a display rotation of 90 or 270 degrees reports its portrait size, and the
//   frame sources turn its frames likewise.
// Image sequences get a regular timeline at a given rate.

#include <string>
#include <vector>

#include "pipeline/store/runs.h"

namespace windbob::video {

struct TimelineOptions {
  double image_sequence_fps = 30;  // image files carry no timestamps
};

struct Timeline {
  store::VideoInfo info;                 // fps is the mean rate of the timeline
  std::vector<store::FrameTime> frames;  // presentation order, t_s from the first frame
  std::int64_t n_packets = 0;            // video packets in the file, presented or not
  std::int64_t n_hidden = 0;             // of which the edit list hides
  int rotation_cw_deg = 0;               // turn applied to show the frames upright
  // The slowest and fastest frame rate over windows of about a second (half the
  // clip when shorter); equal to fps for a steady rate.
  double fps_min = 0, fps_max = 0;
  bool frame_rate_varies() const;  // by more than kFrameRateTolerance of fps
};

// Relative departure of a window's rate from the mean above which the rate is
// called variable (and windbob-decode warns): ~1 % is far above timestamp
// rounding (1 ms in Matroska is 0.1 % of a second).
constexpr double kFrameRateTolerance = 0.01;

// Throws windbob::InputError naming the file for a missing, empty, truncated or
// unreadable video.
Timeline read_timeline(const std::string& path, const TimelineOptions& options = {});

// Index of the timeline frame with this pts, or -1 (binary search; frames sorted).
std::int64_t frame_index_of_pts(const std::vector<store::FrameTime>& frames, std::int64_t pts);

}  // namespace windbob::video
