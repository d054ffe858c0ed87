#pragma once
// A decoded frame as the tracker sees it: 8-bit Y, U (Cb), V (Cr) planes, chroma
// possibly subsampled, never converted to BGR as a whole (DESIGN §3: colour work
// happens only inside the region of interest).

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

namespace windbob::video {

// How Y'CbCr maps to R'G'B': the matrix and whether Y spans 16..235 (limited,
// most video) or 0..255 (full: JPEG, OpenCV's YCrCb).
enum class YuvMatrix { kBt601Limited, kBt709Limited, kBt601Full, kBt709Full };

// Where the subsampled chroma samples sit relative to the luma grid, as the
// stream declares it (H.264/HEVC VUI chroma_sample_loc_type, FFmpeg's
// AVChromaLocation): "left" is chroma sample (0, 0) on luma column 0, midway
// between rows 0 and 1 — the H.264/MPEG-2 default when the stream says nothing;
// "center" the middle of the 2x2 block (JPEG, MPEG-1); "top_left" on luma
// pixel (0, 0); and so on.
enum class ChromaLocation { kLeft, kCenter, kTopLeft, kTop, kBottomLeft, kBottom };

// Position of chroma sample (0, 0) in luma pixels for subsampling by
// 2^shift_x, 2^shift_y (0 along an axis that is not subsampled).
inline cv::Point2d chroma_sample_origin_px(ChromaLocation loc, int shift_x, int shift_y) {
  const double mid_x = ((1 << shift_x) - 1) / 2.0, mid_y = ((1 << shift_y) - 1) / 2.0;
  const double end_y = (1 << shift_y) - 1;
  switch (loc) {
    case ChromaLocation::kLeft: return {0, mid_y};
    case ChromaLocation::kCenter: return {mid_x, mid_y};
    case ChromaLocation::kTopLeft: return {0, 0};
    case ChromaLocation::kTop: return {mid_x, 0};
    case ChromaLocation::kBottomLeft: return {0, end_y};
    case ChromaLocation::kBottom: return {mid_x, end_y};
  }
  return {0, mid_y};
}

inline const char* to_string(ChromaLocation loc) {
  switch (loc) {
    case ChromaLocation::kLeft: return "left";
    case ChromaLocation::kCenter: return "center";
    case ChromaLocation::kTopLeft: return "topleft";
    case ChromaLocation::kTop: return "top";
    case ChromaLocation::kBottomLeft: return "bottomleft";
    case ChromaLocation::kBottom: return "bottom";
  }
  return "left";
}

struct YuvFrame {
  std::int64_t index = 0;           // position in the run's timeline (0-based)
  std::optional<std::int64_t> pts;  // stream timestamp, when the source has one
  cv::Mat y, u, v;                  // CV_8UC1; u and v at chroma resolution
  int chroma_shift_x = 1, chroma_shift_y = 1;  // log2 of the chroma subsampling
  YuvMatrix matrix = YuvMatrix::kBt601Limited;
  ChromaLocation chroma_location = ChromaLocation::kLeft;  // as the stream declares it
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
