#include "pipeline/vision/run_sample.h"

#include <algorithm>

#include "pipeline/core/error.h"

namespace windbob::vision {

std::vector<video::YuvFrame> sample_run_frames(const std::string& video_path, std::int64_t n_frames,
                                               int count,
                                               const video::SourceOptions& source_options) {
  auto source = video::open_frame_source(video_path, source_options);
  const std::int64_t step = std::max<std::int64_t>(1, n_frames / std::max(1, count));
  std::vector<video::YuvFrame> out;
  video::YuvFrame f;
  for (std::int64_t i = 0; static_cast<int>(out.size()) < count && source->next(f); ++i) {
    if (i % step) continue;
    video::YuvFrame c = f;
    c.index = i;
    c.y = f.y.clone();
    c.u = f.u.clone();
    c.v = f.v.clone();
    out.push_back(std::move(c));
  }
  if (out.empty()) throw InputError(video_path, "", "no frame could be decoded");
  return out;
}

}  // namespace windbob::vision
