#pragma once
// A decoded frame as the tracker sees it: 8-bit Y, U (Cb), V (Cr) planes, chroma
// possibly subsampled, never converted to BGR as a whole (colour work
// happens only inside the region of interest).

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

namespace windbob::video {

// How Y'CbCr maps to R'G'B': the matrix and whether Y spans 16..235 (limited,
// most video) or 0..255 (full: JPEG, OpenCV's YCrCb).
enum class YuvMatrix { kBt601Limited, kBt709Limited, kBt601Full, kBt709Full };

struct YuvFrame {
  std::int64_t index = 0;                      // position in the run's timeline (0-based)
  std::optional<std::int64_t> pts;             // stream timestamp, when the source has one
  cv::Mat y, u, v;                             // CV_8UC1; u and v at chroma resolution
  int chroma_shift_x = 1, chroma_shift_y = 1;  // log2 of the chroma subsampling
  YuvMatrix matrix = YuvMatrix::kBt601Limited;
  // The decoder reported this frame damaged: a bitstream error, concealed
  // macroblocks, a missing reference (libavcodec's decode_error_flags and
  // AV_FRAME_FLAG_CORRUPT). Its pixels are partly guessed.
  bool damaged = false;
  // A keyframe: decoded from its own packet alone, so it ends the damage a
  // damaged frame passes on to the frames predicted from it.
  bool keyframe = false;
  int width() const { return y.cols; }
  int height() const { return y.rows; }
};

// Yields a video's frames in presentation order. The planes of a frame stay
// valid until the next call to next(); they are views into decoder memory.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual bool next(YuvFrame& frame) = 0;
  // e.g. "libav:h264" or "opencv:image_sequence"; stored with the results.
  virtual std::string name() const = 0;
};

}  // namespace windbob::video
