#pragma once
// Opens a run's video for pixel decoding: FFmpeg's libavcodec straight to YUV
// planes (the fast path: no whole-frame colour conversion, frame-threaded
// decoding), OpenCV for image sequences and for files libav cannot open.

#include <memory>
#include <string>

#include "pipeline/video/yuv_frame.h"

namespace windbob::video {

struct SourceOptions {
  int decoder_threads = 0;  // 0: as many as libavcodec thinks best (like ffmpeg)
};

// Throws windbob::InputError naming the file when neither path can read it.
std::unique_ptr<FrameSource> open_frame_source(const std::string& path,
                                               const SourceOptions& options = {});

// The two implementations, for tests and benchmarks that want one explicitly.
std::unique_ptr<FrameSource> open_libav_source(const std::string& path,
                                               const SourceOptions& options);
std::unique_ptr<FrameSource> open_opencv_source(const std::string& path);

}  // namespace windbob::video
