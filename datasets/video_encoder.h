#pragma once
// Video files through FFmpeg's libavcodec/libavformat, fed planar YUV 4:2:0
// frames: H.264 in MP4 for the campaigns (libx264), and the other codecs and
// containers people film with (HEVC, Motion JPEG in AVI, VP9 in WebM) for the
// decoder's tests. Chosen over cv::VideoWriter because the generator renders in
// YUV directly (no BGR round trip per frame) and needs the preset, CRF, thread
// count, timestamps and display matrix, which cv::VideoWriter in OpenCV 4.6 does
// not expose. The file is written beside the target and renamed by finish(): no
// half-written videos.

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace windbob::synth {

struct EncoderOptions {
  int crf = 23;  // constant rate factor (x264/x265/VP9; lower = better)
  // x264/x265 speed/size trade-off. "ultrafast" (no B-frames, CAVLC, no
  // deblocking) is what a webcam's own encoder makes — about 3 Mbit/s at 1080p
  // here — and encodes ~3× faster than "veryfast" (B-frames, CABAC, deblocking,
  // like a phone's).
  std::string preset = "ultrafast";
  int threads = 0;  // 0: the encoder chooses
  // libavcodec encoder name: libx264, libx265, libvpx-vp9 or mjpeg. The
  // container follows the file name (.mp4, .mov, .mkv, .webm, .avi).
  std::string codec = "libx264";
  int keyframe_interval_frames = 0;  // 0: every 2 s, like webcams
  // Timestamp resolution; 0: one tick per frame (constant rate). Variable frame
  // rates (write_at) need a finer one, e.g. 90000 as phones use.
  int ticks_per_s = 0;
  // A player turns the stored frames clockwise by this (0, 90, 180, 270) to
  // show them: a phone held upright writes 90 on its landscape sensor's frames.
  int display_rotation_cw_deg = 0;
};

class VideoWriter {
 public:
  // The container's nominal frame rate is fps_num / fps_den ("what the container
  // says"); width and height are those of the stored (unturned) frames.
  VideoWriter(std::string path, int width, int height, int fps_num, int fps_den,
              const EncoderOptions& options = {});
  ~VideoWriter();  // without finish(): deletes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame as an I420 image (cv::COLOR_BGR2YUV_I420 layout: height·3/2 rows
  // of width bytes: Y, then U, then V; BT.601 limited range), the next at the
  // nominal rate.
  void write(const cv::Mat& i420);
  // The same, shown at t_s (seconds from the first frame; strictly increasing
  // once rounded to ticks). For variable frame rates.
  void write_at(const cv::Mat& i420, double t_s);
  // Flushes the encoder, writes the trailer and moves the file into place.
  void finish();
  long frames_written() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
};

// Whether this libavcodec has the named encoder (Debian's has libx264,
// libx265, libvpx-vp9 and mjpeg; other builds may not).
bool have_encoder(const std::string& codec);

// What a phone's or desktop editor's trim makes of an MP4, without
// re-encoding: the packets from the keyframe at or before start_s on, with an
// edit list that shows only [start_s, end_s) of the original presentation
// (end_s <= 0: to the end). A player (and libavformat) decodes the leading
// packets for their references but shows none of them. The copy keeps the
// original's display matrix. Throws std::runtime_error naming the file.
void write_trimmed_mp4(const std::string& from, const std::string& to, double start_s,
                       double end_s = 0);

}  // namespace windbob::synth
