#include "pipeline/video/frame_source.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/core/error.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"
#include "pipeline/video/timeline.h"

namespace windbob::video {
namespace {

using testing::ScratchDir;

testing::ClipSpec clip() {
  testing::ClipSpec s;
  s.width = 192;
  s.height = 108;
  s.n_frames = 40;
  s.radius_px = 9;
  s.centre_px = [](double t) { return cv::Point2d(50 + 90 * t, 54); };
  return s;
}

TEST(FrameSourceTest, LibavYieldsEveryTimelineFrameAsYuv420Planes) {
  ScratchDir dir;
  testing::write_mp4(clip(), dir / "a.mp4");
  const Timeline tl = read_timeline(dir / "a.mp4");
  auto src = open_frame_source(dir / "a.mp4");
  EXPECT_EQ(src->name(), "libav:h264");
  // The oracle: OpenCV's own decoder (BGR) converted to luma.
  cv::VideoCapture cap(dir / "a.mp4");
  ASSERT_TRUE(cap.isOpened());
  YuvFrame f;
  std::int64_t n = 0;
  cv::Mat bgr, ycrcb;
  while (src->next(f)) {
    ASSERT_TRUE(f.pts.has_value());
    EXPECT_EQ(frame_index_of_pts(tl.frames, *f.pts), n);
    EXPECT_EQ(f.y.size(), cv::Size(192, 108));
    EXPECT_EQ(f.u.size(), cv::Size(96, 54));
    EXPECT_EQ(f.chroma_shift_x, 1);
    EXPECT_EQ(f.matrix, YuvMatrix::kBt601Limited);
    ASSERT_TRUE(cap.read(bgr));
    // Limited-range luma from OpenCV's BGR: 16 + 219/255 * full-range luma.
    cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2GRAY);
    cv::Mat y_limited;
    ycrcb.convertTo(y_limited, CV_8U, 219.0 / 255.0, 16);
    cv::Mat diff;
    cv::absdiff(y_limited, f.y, diff);
    EXPECT_LT(cv::mean(diff)[0], 2.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, tl.info.n_frames);
}

TEST(FrameSourceTest, ImageSequenceYieldsFullResolutionYCbCr) {
  ScratchDir dir;
  testing::write_png_sequence(clip(), dir / "seq");
  auto src = open_frame_source(dir / "seq");
  EXPECT_EQ(src->name(), "opencv:image_sequence");
  YuvFrame f;
  int n = 0;
  while (src->next(f)) {
    EXPECT_EQ(f.u.size(), f.y.size());
    EXPECT_EQ(f.matrix, YuvMatrix::kBt601Full);
    if (n == 3) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%05d.png", n);
      cv::Mat gray;
      cv::cvtColor(cv::imread(dir / "seq" + name), gray, cv::COLOR_BGR2GRAY);
      EXPECT_LE(cv::norm(gray, f.y, cv::NORM_INF), 1);  // rounding only
    }
    ++n;
  }
  EXPECT_EQ(n, 40);
}

TEST(FrameSourceTest, UnreadableInputsThrowInputError) {
  ScratchDir dir;
  EXPECT_THROW(open_frame_source(dir / "missing.mp4"), InputError);
  testing::write_garbage(dir / "garbage.avi", 5000);
  EXPECT_THROW(open_frame_source(dir / "garbage.avi"), InputError);
}

}  // namespace
}  // namespace windbob::video
