#pragma once
// Frames spread evenly over a whole run (decoded in a pass of their own, kept
// as copies): what a scene with no still stretch is learnt from, since the
// ball is elsewhere in most of them.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/video/frame_source.h"
#include "pipeline/video/yuv_frame.h"

namespace windbob::vision {

// count frames of the n_frames the run has, at equal steps from the first
// (fewer when the video is shorter); index is the frame's position in decode
// order. Throws InputError naming the file when nothing decodes.
std::vector<video::YuvFrame> sample_run_frames(const std::string& video_path, std::int64_t n_frames,
                                               int count, const video::SourceOptions& source);

}  // namespace windbob::vision
