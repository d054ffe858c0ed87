// The fallback path: OpenCV reads image sequences (and videos libav could not
// open) as BGR; each frame becomes full-resolution YCbCr planes (OpenCV's YCrCb
// is full-range BT.601), so the tracker has one input type.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/core/error.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/image_sequence.h"

namespace windbob::video {

namespace {

class OpenCvSource : public FrameSource {
 public:
  explicit OpenCvSource(const std::string& path) : path_(path) {
    if (is_image_sequence(path)) {
      files_ = list_image_sequence(path);
    } else if (!cap_.open(path) || !cap_.isOpened()) {
      throw InputError(path, "", "neither FFmpeg nor OpenCV can open it as a video");
    }
  }
  std::string name() const override {
    return files_.empty() ? "opencv:videocapture" : "opencv:image_sequence";
  }

  bool next(YuvFrame& out) override {
    if (!files_.empty()) {
      if (next_ >= files_.size()) return false;
      bgr_ = cv::imread(files_[next_], cv::IMREAD_COLOR);
      if (bgr_.empty())
        throw InputError(files_[next_], "",
                         "unreadable image (frame " + std::to_string(next_) + ")");
    } else if (!cap_.read(bgr_) || bgr_.empty()) {
      return false;
    }
    if (size_.area() == 0) size_ = bgr_.size();
    if (bgr_.size() != size_)
      throw InputError(files_.empty() ? path_ : files_[next_], "",
                       "frame " + std::to_string(next_) + " is " + std::to_string(bgr_.cols) + "x" +
                           std::to_string(bgr_.rows) + ", the first was " +
                           std::to_string(size_.width) + "x" + std::to_string(size_.height));
    cv::cvtColor(bgr_, ycrcb_, cv::COLOR_BGR2YCrCb);
    cv::split(ycrcb_, planes_);
    out.index = static_cast<std::int64_t>(next_);
    out.pts = static_cast<std::int64_t>(next_);
    out.y = planes_[0];
    out.v = planes_[1];
    out.u = planes_[2];
    out.chroma_shift_x = out.chroma_shift_y = 0;
    out.matrix = YuvMatrix::kBt601Full;
    // OpenCV says nothing of damage; each image of a sequence stands alone.
    out.damaged = false;
    out.keyframe = !files_.empty();
    ++next_;
    return true;
  }

 private:
  std::string path_;
  std::vector<std::string> files_;
  cv::VideoCapture cap_;
  size_t next_ = 0;
  cv::Size size_;
  cv::Mat bgr_, ycrcb_;
  cv::Mat planes_[3];
};

}  // namespace

std::unique_ptr<FrameSource> open_opencv_source(const std::string& path) {
  return std::make_unique<OpenCvSource>(path);
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& path,
                                               const SourceOptions& options) {
  if (is_image_sequence(path)) return open_opencv_source(path);
  try {
    return open_libav_source(path, options);
  } catch (const InputError& libav_error) {
    if (libav_error.problem() == "no such file") throw;
    try {
      return open_opencv_source(path);
    } catch (const InputError&) {
      throw libav_error;  // libav's message is the more informative one
    }
  }
}

}  // namespace windbob::video
