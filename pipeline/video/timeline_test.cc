#include "pipeline/video/timeline.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "pipeline/core/error.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"

namespace windbob::video {
namespace {

using testing::ClipSpec;
using testing::ScratchDir;

ClipSpec small_clip(int n_frames = 30) {
  ClipSpec s;
  s.width = 160;
  s.height = 96;
  s.n_frames = n_frames;
  s.radius_px = 8;
  s.centre_px = [](double t) { return cv::Point2d(40 + 60 * t, 48); };
  return s;
}

void expect_input_error(const std::string& path, const std::string& needle) {
  try {
    read_timeline(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(TimelineTest, Mp4TimelineFromPacketTimestamps) {
  ScratchDir dir;
  testing::write_mp4(small_clip(45), dir / "a.mp4");
  const Timeline tl = read_timeline(dir / "a.mp4");
  EXPECT_EQ(tl.info.n_frames, 45);
  ASSERT_EQ(tl.frames.size(), 45u);
  EXPECT_EQ(tl.info.width, 160);
  EXPECT_EQ(tl.info.height, 96);
  EXPECT_EQ(tl.info.codec, "h264");
  EXPECT_NEAR(tl.info.fps, 30.0, 1e-6);
  EXPECT_NEAR(tl.info.duration_s, 1.5, 1e-6);
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    EXPECT_EQ(tl.frames[i].frame, static_cast<std::int64_t>(i));
    EXPECT_NEAR(tl.frames[i].t_s, i / 30.0, 1e-6);
    EXPECT_EQ(frame_index_of_pts(tl.frames, *tl.frames[i].pts), static_cast<std::int64_t>(i));
  }
  EXPECT_EQ(tl.info.checksum.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(read_timeline(dir / "a.mp4").info.checksum, tl.info.checksum);
  testing::write_mp4(small_clip(44), dir / "b.mp4");
  EXPECT_NE(read_timeline(dir / "b.mp4").info.checksum, tl.info.checksum);
}

TEST(TimelineTest, VariableFrameRateFollowsTimestampsNotFrameCount) {
  ScratchDir dir;
  testing::write_png_sequence(small_clip(20), dir / "png");
  // Frames 0-9 at 30 fps, then a 0.1 s stall, then 30 fps again (a webcam hiccup).
  const std::string cmd = "ffmpeg -loglevel error -y -framerate 30 -i '" + dir / "png" +
                          "/frame_%05d.png' -vf \"setpts='(N/30+gte(N,10)*0.1)/TB'\" -fps_mode "
                          "passthrough -c:v libx264 -preset veryfast -pix_fmt yuv420p '" +
                          dir / "vfr.mkv" + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Timeline tl = read_timeline(dir / "vfr.mkv");
  ASSERT_EQ(tl.frames.size(), 20u);
  for (int i = 0; i < 20; ++i)
    EXPECT_NEAR(tl.frames[i].t_s, i / 30.0 + (i >= 10 ? 0.1 : 0.0), 2e-3) << i;
  EXPECT_NEAR(tl.info.fps, 19 / (19 / 30.0 + 0.1), 0.05);
}

TEST(TimelineTest, ImageSequenceDirectoryAndPattern) {
  ScratchDir dir;
  testing::write_png_sequence(small_clip(12), dir / "seq");
  TimelineOptions opt;
  opt.image_sequence_fps = 25;
  for (const std::string& p : {dir / "seq", dir / "seq/frame_%05d.png"}) {
    const Timeline tl = read_timeline(p, opt);
    EXPECT_EQ(tl.info.n_frames, 12) << p;
    EXPECT_EQ(tl.info.width, 160);
    EXPECT_NEAR(tl.frames[11].t_s, 11 / 25.0, 1e-12);
    EXPECT_EQ(tl.info.codec, "image_sequence");
  }
  std::ofstream(dir / "seq/frame_00012.png") << "not a png";
  try {
    read_timeline(dir / "seq", opt);
    ADD_FAILURE() << "bad frame accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir / "seq/frame_00012.png");
    EXPECT_NE(std::string(e.what()).find("not an image"), std::string::npos) << e.what();
  }
  std::filesystem::create_directories(dir / "empty");
  expect_input_error(dir / "empty", "no image files");
}

TEST(TimelineTest, BadFilesGiveClearErrors) {
  ScratchDir dir;
  expect_input_error(dir / "missing.mp4", "no such file");
  std::ofstream(dir / "empty.mp4").close();
  expect_input_error(dir / "empty.mp4", "empty file");
  testing::write_garbage(dir / "garbage.mp4", 20000);
  expect_input_error(dir / "garbage.mp4", "not a video");
  testing::write_mp4(small_clip(60), dir / "full.mp4");
  testing::truncate_copy(dir / "full.mp4", dir / "cut.mp4", 0.6);  // index at the end: lost
  expect_input_error(dir / "cut.mp4", "not a video");
  testing::write_mp4(small_clip(60), dir / "fast.mp4", 16, /*faststart=*/true);
  testing::truncate_copy(dir / "fast.mp4", dir / "fastcut.mp4", 0.6);  // index first, data cut
  expect_input_error(dir / "fastcut.mp4", "truncated");
}

}  // namespace
}  // namespace windbob::video
