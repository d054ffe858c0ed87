#pragma once
// H.264 in MP4 through FFmpeg's libavcodec/libavformat (libx264), fed planar
// YUV 4:2:0 frames. Chosen over cv::VideoWriter because the generator renders in
// YUV directly (no BGR round trip per frame) and needs the x264 preset, CRF and
// thread count, which cv::VideoWriter in OpenCV 4.6 does not expose. The file is
// written beside the target and renamed by finish(): no half-written videos.

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace windbob::synth {

struct EncoderOptions {
  int crf = 23;                     // x264 constant rate factor (lower = better)
  // x264 speed/size trade-off. "ultrafast" (no B-frames, CAVLC, no deblocking)
  // is what a webcam's own encoder makes — about 3 Mbit/s at 1080p here — and
  // encodes ~3× faster than "veryfast".
  std::string preset = "ultrafast";
  int threads = 0;                  // 0: x264 chooses
};

class H264Writer {
 public:
  // The container's frame rate is fps_num / fps_den ("what the container says").
  H264Writer(std::string path, int width, int height, int fps_num, int fps_den,
             const EncoderOptions& options = {});
  ~H264Writer();  // without finish(): deletes the partial file
  H264Writer(const H264Writer&) = delete;
  H264Writer& operator=(const H264Writer&) = delete;

  // One frame as an I420 image (cv::COLOR_BGR2YUV_I420 layout: height·3/2 rows
  // of width bytes: Y, then U, then V).
  void write(const cv::Mat& i420);
  // Flushes the encoder, writes the trailer and moves the file into place.
  void finish();
  long frames_written() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

}  // namespace windbob::synth
