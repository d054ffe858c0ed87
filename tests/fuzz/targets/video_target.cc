// The video demux and decode path on arbitrary bytes: the timeline that
// windbob-decode reads without decoding, then the first frames through the
// libav frame source that windbob-track decodes.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "pipeline/core/error.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/timeline.h"
#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {

namespace {

// Frames decoded per input: enough to pass the first keyframe and a few
// predicted frames, few enough to keep thousands of inputs a minute.
constexpr int kMaxFrames = 8;

// This process's input file, rewritten for every input (libavformat opens a
// path; the ".mp4" only helps its probe, the bytes decide).
const std::string& input_path() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp") + "/windbob-fuzz-video-" +
           std::to_string(getpid()) + ".mp4";
  }();
  return path;
}

// Reads the first and last byte of every row of a plane, so that a plane
// reaching outside its frame buffer trips AddressSanitizer here.
unsigned touch(const cv::Mat& plane) {
  unsigned sum = 0;
  if (plane.empty()) return sum;
  if (plane.type() != CV_8UC1) throw std::logic_error("a plane that is not 8-bit single channel");
  for (int r = 0; r < plane.rows; ++r) {
    const unsigned char* row = plane.ptr<unsigned char>(r);
    sum += row[0] + row[plane.cols - 1];
  }
  return sum;
}

}  // namespace

FuzzOutcome fuzz_video(std::string_view bytes) {
  const std::string& path = input_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  try {
    const video::Timeline timeline = video::read_timeline(path);
    const auto source = video::open_libav_source(path, video::SourceOptions{.decoder_threads = 1});
    video::YuvFrame frame;
    int decoded = 0;
    volatile unsigned sink = 0;
    while (decoded < kMaxFrames && source->next(frame)) {
      if (frame.y.empty()) throw std::logic_error("a decoded frame without a luma plane");
      sink = sink + touch(frame.y) + touch(frame.u) + touch(frame.v);
      ++decoded;
    }
    return {!timeline.frames.empty(), timeline.frames.empty() ? path + ": no frames" : ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  }
}

}  // namespace windbob::fuzz
