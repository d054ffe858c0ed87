// The timeline as a player shows it, for the files people actually record:
// H.264 with B-frames, editor-trimmed MP4s (edit lists), portrait phone videos
// (display rotation), variable frame rates, HEVC, Motion JPEG in AVI, VP9 in
// WebM and image sequences. Each clip is made here with known truth — every
// frame carries its number (test_clip.h frame_code) — and the timeline, the
// decoded frames and their content are checked against it.

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

extern "C" {
#include <libavformat/avformat.h>
}

#include "datasets/video_encoder.h"
#include "pipeline/video/frame_source.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"
#include "pipeline/video/timeline.h"

namespace windbob::video {
namespace {

using testing::ClipSpec;
using testing::ClipTruth;
using testing::ScratchDir;

ClipSpec coded_clip(int width, int height, int n_frames) {
  ClipSpec s;
  s.width = width;
  s.height = height;
  s.n_frames = n_frames;
  s.radius_px = 8;
  s.frame_code = true;
  s.clutter_area = cv::Rect(0, height / 2, width, height / 2);  // clear of the code
  s.centre_px = [=](double t) {
    return cv::Point2d(0.3 * width + 0.3 * width * t / 3, 0.4 * height);
  };
  return s;
}

// The container's view, independent of the timeline code: packets in the
// stream, how many the edit list hides, and whether any arrive out of
// presentation order (B-frames).
struct Packets {
  int total = 0, discarded = 0, reordered = 0;
};

Packets count_packets(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return {};
  avformat_find_stream_info(fmt, nullptr);
  const int vs = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  Packets p;
  AVPacket* pkt = av_packet_alloc();
  std::int64_t max_pts = INT64_MIN;
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == vs) {
      ++p.total;
      p.discarded += (pkt->flags & AV_PKT_FLAG_DISCARD) != 0;
      if (pkt->pts != AV_NOPTS_VALUE) {
        p.reordered += pkt->pts < max_pts;
        max_pts = std::max(max_pts, pkt->pts);
      }
    }
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  avformat_close_input(&fmt);
  return p;
}

// What the file should show: frames first..first+n-1 of the clip, at their
// clip times less the first one's, at this size.
struct Shown {
  int first = 0, n = 0;
  int width = 0, height = 0;
  double time_tolerance_s = 1e-6;
};

// Checks timeline and decoded frames against the truth; returns the timeline.
Timeline expect_shown(const std::string& path, const ClipTruth& truth, const Shown& want) {
  const Timeline tl = read_timeline(path);
  EXPECT_EQ(tl.info.n_frames, want.n) << path;
  EXPECT_EQ(tl.info.width, want.width) << path;
  EXPECT_EQ(tl.info.height, want.height) << path;
  EXPECT_EQ(tl.frames.size(), static_cast<size_t>(want.n)) << path;
  const double t0 = truth.t_s.at(want.first);
  for (size_t i = 0; i < tl.frames.size() && i < static_cast<size_t>(want.n); ++i)
    EXPECT_NEAR(tl.frames[i].t_s, truth.t_s.at(want.first + i) - t0, want.time_tolerance_s)
        << path << " frame " << i;

  auto src = open_frame_source(path);
  YuvFrame f;
  int n = 0, wrong_index = 0, wrong_content = 0;
  while (src->next(f)) {
    EXPECT_EQ(f.y.size(), cv::Size(want.width, want.height)) << path;
    EXPECT_EQ(f.u.cols, (want.width + (1 << f.chroma_shift_x) - 1) >> f.chroma_shift_x) << path;
    EXPECT_EQ(f.u.rows, (want.height + (1 << f.chroma_shift_y) - 1) >> f.chroma_shift_y) << path;
    const std::int64_t idx = f.pts ? frame_index_of_pts(tl.frames, *f.pts) : -1;
    const int code = testing::read_frame_code(f.y);
    if (idx != n) ++wrong_index;
    if (code != want.first + n) ++wrong_content;
    if (idx != n || code != want.first + n)
      ADD_FAILURE() << path << ": decoded frame " << n << " maps to timeline frame " << idx
                    << " and shows clip frame " << code << ", expected " << want.first + n;
    if (wrong_index + wrong_content > 3) break;  // one mistake, not a hundred lines
    ++n;
  }
  if (wrong_index + wrong_content <= 3) {
    EXPECT_EQ(n, want.n) << path << ": frames decoded";
  }
  return tl;
}

TEST(TimelineFormatsTest, H264WithBFramesInPresentationOrder) {
  ScratchDir dir;
  synth::EncoderOptions enc;
  enc.preset = "veryfast";  // B-frames, CABAC, deblocking: a phone's encoder, not a webcam's
  enc.crf = 18;
  const auto truth = testing::write_video(coded_clip(160, 96, 45), dir / "b.mp4", enc);
  const Packets p = count_packets(dir / "b.mp4");
  ASSERT_GT(p.reordered, 0) << "the clip has no B-frames; the test would prove nothing";
  EXPECT_EQ(p.total, 45);
  const Timeline tl = expect_shown(dir / "b.mp4", truth, {0, 45, 160, 96});
  EXPECT_NEAR(tl.info.fps, 30, 1e-9);
  EXPECT_NEAR(tl.info.duration_s, 1.5, 1e-9);
  EXPECT_FALSE(tl.frame_rate_varies()) << tl.fps_min << " to " << tl.fps_max;
  EXPECT_EQ(tl.rotation_cw_deg, 0);
}

TEST(TimelineFormatsTest, EditListShowsOnlyTheTrimmedFrames) {
  ScratchDir dir;
  synth::EncoderOptions enc;
  enc.preset = "veryfast";
  enc.keyframe_interval_frames = 30;
  const auto truth = testing::write_video(coded_clip(160, 96, 90), dir / "full.mp4", enc);
  // The cut falls mid-GOP at both ends, as an editor's trim does: frames 12..74.
  synth::write_trimmed_mp4(dir / "full.mp4", dir / "trim.mp4", 12 / 30.0, 75 / 30.0);
  const Packets p = count_packets(dir / "trim.mp4");
  EXPECT_EQ(p.total, 90) << "all packets from the keyframe before the cut";
  EXPECT_EQ(p.total - p.discarded, 63) << "the edit list hides the rest";
  const Timeline tl = expect_shown(dir / "trim.mp4", truth, {12, 63, 160, 96});
  EXPECT_EQ(tl.n_packets, 90);
  EXPECT_EQ(tl.n_hidden, 27);
  EXPECT_NEAR(tl.info.duration_s, 63 / 30.0, 1e-6);
  EXPECT_NEAR(tl.info.fps, 30, 1e-6);
  // An end cut a GOP before the last keyframe of a webcam's stream (no
  // B-frames): libavformat leaves the packets past the next keyframe out of
  // its index, which is not truncation.
  enc.preset = "ultrafast";
  testing::write_video(coded_clip(160, 96, 90), dir / "webcam.mp4", enc);
  synth::write_trimmed_mp4(dir / "webcam.mp4", dir / "short.mp4", 12 / 30.0, 40 / 30.0);
  EXPECT_LT(count_packets(dir / "short.mp4").total, 90);
  expect_shown(dir / "short.mp4", truth, {12, 28, 160, 96});
  // A leading trim only: to the end.
  synth::write_trimmed_mp4(dir / "full.mp4", dir / "head.mp4", 40 / 30.0);
  expect_shown(dir / "head.mp4", truth, {40, 50, 160, 96});
}

class RotationTest : public ::testing::TestWithParam<int> {};

TEST_P(RotationTest, PortraitPhoneVideoIsShownUpright) {
  const int rot = GetParam();
  ScratchDir dir;
  synth::EncoderOptions enc;
  enc.preset = "veryfast";
  enc.display_rotation_cw_deg = rot;
  const auto truth = testing::write_video(coded_clip(96, 160, 20), dir / "r.mp4", enc);
  const Timeline tl = expect_shown(dir / "r.mp4", truth, {0, 20, 96, 160});
  EXPECT_EQ(tl.rotation_cw_deg, rot);

  // The oracle for the turn's direction is a player, not this code: ffmpeg
  // turns by the display matrix on its own.
  const std::string cmd = "ffmpeg -loglevel error -i '" + dir / "r.mp4" +
                          "' -frames:v 1 -f rawvideo -pix_fmt yuv420p -";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_TRUE(pipe);
  cv::Mat i420(160 * 3 / 2, 96, CV_8UC1);
  const size_t got = std::fread(i420.data, 1, i420.total(), pipe);
  pclose(pipe);
  ASSERT_EQ(got, i420.total()) << "ffmpeg did not show a 96x160 frame";
  const cv::Mat shown = i420.rowRange(0, 160);
  auto src = open_frame_source(dir / "r.mp4");
  YuvFrame f;
  ASSERT_TRUE(src->next(f));
  cv::Mat diff;
  cv::absdiff(shown, f.y, diff);
  EXPECT_LT(cv::mean(diff)[0], 1.0);

  // Trimmed on the phone: the copy keeps the turn.
  synth::write_trimmed_mp4(dir / "r.mp4", dir / "rt.mp4", 5 / 30.0);
  expect_shown(dir / "rt.mp4", truth, {5, 15, 96, 160});
}

INSTANTIATE_TEST_SUITE_P(Turns, RotationTest, ::testing::Values(90, 180, 270),
                         [](const auto& info) { return "cw" + std::to_string(info.param); });

TEST(TimelineFormatsTest, VariableFrameRateTimesAreThePresentedTimestamps) {
  ScratchDir dir;
  // A webcam's hiccups: 30 fps, a 0.1 s stall, then 24 fps with jitter.
  ClipSpec s = coded_clip(160, 96, 60);
  double t = 0;
  for (int k = 0; k < s.n_frames; ++k) {
    s.frame_times_s.push_back(t);
    t += k < 35 ? 1 / 30.0 : k == 35 ? 0.1 : 1 / 24.0 + (k % 2 ? 2e-3 : -2e-3);
  }
  synth::EncoderOptions enc;
  enc.preset = "veryfast";
  enc.ticks_per_s = 90000;
  const auto truth = testing::write_video(s, dir / "vfr.mp4", enc);
  ASSERT_GT(count_packets(dir / "vfr.mp4").reordered, 0) << "no B-frames";
  const Timeline tl = expect_shown(dir / "vfr.mp4", truth, {0, 60, 160, 96, 1.0 / 90000});
  const double span_s = s.frame_times_s.back();
  EXPECT_NEAR(tl.info.fps, 59 / span_s, 1e-3);
  EXPECT_TRUE(tl.frame_rate_varies());
  // Windows of about a second (26 intervals): the first ones within the 30 fps
  // part, the slowest one holds the stall and 24 fps.
  EXPECT_NEAR(tl.fps_max, 30.0, 1e-3);
  EXPECT_LT(tl.fps_min, 24.0);
}

struct Format {
  std::string name, codec, file;
  std::string decoder;  // timeline codec name
  double time_tolerance_s;
};

class OtherFormatsTest : public ::testing::TestWithParam<Format> {};

TEST_P(OtherFormatsTest, DecodedThroughTheSamePath) {
  const Format& fmt = GetParam();
  if (!synth::have_encoder(fmt.codec))
    GTEST_SKIP() << "this libavcodec has no " << fmt.codec << " encoder";
  ScratchDir dir;
  synth::EncoderOptions enc;
  enc.codec = fmt.codec;
  enc.preset = "veryfast";
  enc.crf = 20;
  const auto truth = testing::write_video(coded_clip(160, 96, 30), dir / fmt.file, enc);
  const Timeline tl = expect_shown(dir / fmt.file, truth, {0, 30, 160, 96, fmt.time_tolerance_s});
  EXPECT_EQ(tl.info.codec, fmt.decoder);
  EXPECT_NEAR(tl.info.fps, 30, 30 * 0.01);
  EXPECT_EQ(open_frame_source(dir / fmt.file)->name(), "libav:" + fmt.decoder);
}

INSTANTIATE_TEST_SUITE_P(Codecs, OtherFormatsTest,
                         ::testing::Values(Format{"hevc_mp4", "libx265", "a.mp4", "hevc", 1e-6},
                                           Format{"mjpeg_avi", "mjpeg", "a.avi", "mjpeg", 1e-6},
                                           // WebM stores milliseconds.
                                           Format{"vp9_webm", "libvpx-vp9", "a.webm", "vp9", 1e-3}),
                         [](const auto& info) { return info.param.name; });

TEST(TimelineFormatsTest, ImageSequenceFramesInOrder) {
  ScratchDir dir;
  const auto truth = testing::write_png_sequence(coded_clip(160, 96, 15), dir / "seq");
  expect_shown(dir / "seq", truth, {0, 15, 160, 96, 1e-12});
}

}  // namespace
}  // namespace windbob::video
