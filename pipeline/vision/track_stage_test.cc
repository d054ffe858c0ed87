#include "pipeline/vision/track_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/video_encoder.h"
#include "pipeline/core/error.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/video/decode_stage.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"

namespace windbob::vision {
namespace {

using video::testing::ScratchDir;

video::testing::ClipSpec clip(int n) {
  video::testing::ClipSpec s;
  s.width = 320;
  s.height = 180;
  s.n_frames = n;
  s.radius_px = 10;
  s.centre_px = video::testing::pendulum_path({160, -40}, 190, 0.5, 1.2, 0.2);
  s.clutter_area = cv::Rect(0, 0, 320, 60);
  return s;
}

TEST(TrackStageTest, StoresOneDetectionPerFrameSkipsWhenFreshKeepsResultsOnFailure) {
  ScratchDir dir;
  const std::string video_path = dir / "run.mp4";
  const auto truth = video::testing::write_mp4(clip(40), video_path);
  store::Database db = store::Database::open(dir / "s.sqlite");
  store::put_run(db, store::RunRecord{"free", "free_swing", {}, video_path, {}, {}, {}, {}});

  EXPECT_THROW(run_track(db, "free"), InputError);  // not decoded yet
  video::run_decode(db, "free");
  std::vector<std::pair<std::int64_t, std::int64_t>> progress;
  TrackOptions opt;
  opt.progress = [&](std::int64_t done, std::int64_t total) { progress.emplace_back(done, total); };
  const auto s = run_track(db, "free", opt);
  EXPECT_FALSE(s.skipped);
  EXPECT_EQ(s.frames, 40);
  EXPECT_GT(s.frames_per_s, 0);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back(), std::make_pair(std::int64_t{40}, std::int64_t{40}));

  const auto dets = store::get_detections(db, "free");
  ASSERT_EQ(dets.size(), 40u);
  const auto frames = store::get_frames(db, "free");
  for (size_t i = 0; i < dets.size(); ++i) {
    EXPECT_EQ(dets[i].frame, static_cast<std::int64_t>(i));
    EXPECT_DOUBLE_EQ(dets[i].t_s, frames[i].t_s);
    ASSERT_EQ(dets[i].status, "ok") << i;
    EXPECT_NEAR(*dets[i].cx_px, truth.centre_px[i].x, 1.0);
    EXPECT_NEAR(*dets[i].cy_px, truth.centre_px[i].y, 1.0);
  }
  const auto settings = store::get_tracking_settings(db, "free");
  ASSERT_TRUE(settings);
  EXPECT_EQ(settings->colour_source, "auto");
  EXPECT_EQ(settings->decoder, "libav:h264");

  EXPECT_TRUE(run_track(db, "free").skipped);
  // A new decode (e.g. forced) makes tracking stale.
  video::DecodeOptions force;
  force.force = true;
  video::run_decode(db, "free", force);
  EXPECT_FALSE(run_track(db, "free").skipped);

  // The video is damaged behind the store's back (same size and timeline in the
  // store): tracking fails clearly and the earlier detections stay intact.
  video::testing::write_garbage(video_path, 4000);
  TrackOptions again;
  again.force = true;
  try {
    run_track(db, "free", again);
    ADD_FAILURE() << "garbage video accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), video_path);
  }
  EXPECT_EQ(store::get_detections(db, "free").size(), 40u);
  EXPECT_EQ(store::get_detections(db, "free")[5].status, "ok");
  EXPECT_EQ(store::list_stage_runs(db).back().status, "failed");
}

TEST(TrackStageTest, ManifestColourRangeIsUsed) {
  ScratchDir dir;
  const std::string video_path = dir / "run.mp4";
  video::testing::write_mp4(clip(12), video_path);
  store::Database db = store::Database::open(dir / "s.sqlite");
  store::put_campaign(
      db, store::CampaignRecord{
              "c", dir / "m.json",
              R"({"tracking": {"hsv_low": [150, 70, 60], "hsv_high": [179, 255, 255]}})", ""});
  store::put_run(db, store::RunRecord{"w", "wind", 30.0, video_path, {}, {}, {}, {}});
  const auto range = manifest_hsv_range(db);
  ASSERT_TRUE(range);
  EXPECT_EQ(range->low[0], 150);
  video::run_decode(db, "w");
  run_track(db, "w");
  const auto settings = store::get_tracking_settings(db, "w");
  EXPECT_EQ(settings->colour_source, "manifest");
  EXPECT_EQ(settings->hsv_low[1], 70);
  for (const auto& d : store::get_detections(db, "w")) EXPECT_EQ(d.status, "ok");
}

TEST(TrackStageTest, DecodedFramesOutsideTheTimelineAreAnError) {
  ScratchDir dir;
  const std::string video_path = dir / "run.mp4";
  synth::EncoderOptions enc;
  enc.ticks_per_s = 90000;
  video::testing::ClipSpec spec = clip(20);
  video::testing::write_video(spec, video_path, enc);
  store::Database db = store::Database::open(dir / "s.sqlite");
  store::put_run(db, store::RunRecord{"r", "free_swing", {}, video_path, {}, {}, {}, {}});
  video::run_decode(db, "r");
  // Re-encoded at another rate behind the store's back: as many frames, other times.
  spec.fps = 25;
  video::testing::write_video(spec, video_path, enc);
  try {
    run_track(db, "r");
    ADD_FAILURE() << "frames at other times accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), video_path);
    EXPECT_NE(std::string(e.what()).find("not in its timeline of 20 frames"), std::string::npos)
        << e.what();
  }
}

// Decode and track agree frame for frame on the files phones and editors make:
// every presented frame is tracked once, at its presented time, and the ball is
// where the generator put it in that frame (in the upright picture).
struct RecordedCase {
  std::string name;
  int first_shown = 0, n_shown = 0;
};

class RecordedVideoTrackTest : public ::testing::TestWithParam<RecordedCase> {};

TEST_P(RecordedVideoTrackTest, DecodeAndTrackAgreeFrameForFrame) {
  const RecordedCase& c = GetParam();
  ScratchDir dir;
  const std::string video_path = dir / "run.mp4";
  video::testing::ClipSpec spec = clip(c.name == "trimmed" ? 90 : 60);
  spec.centre_px = video::testing::pendulum_path({160, -40}, 190, 0.5, 1.2, 0.6);
  synth::EncoderOptions enc;
  enc.preset = "veryfast";  // B-frames
  enc.crf = 18;
  enc.keyframe_interval_frames = 30;
  video::testing::ClipTruth truth;
  if (c.name == "trimmed") {
    truth = video::testing::write_video(spec, dir / "full.mp4", enc);
    synth::write_trimmed_mp4(dir / "full.mp4", video_path, c.first_shown / 30.0,
                             (c.first_shown + c.n_shown) / 30.0);
  } else if (c.name == "portrait") {
    spec.width = 180;
    spec.height = 320;
    spec.clutter_area = cv::Rect(0, 0, 180, 60);
    spec.centre_px = video::testing::pendulum_path({90, -40}, 190, 0.3, 1.2, 0.6);
    enc.display_rotation_cw_deg = 90;
    truth = video::testing::write_video(spec, video_path, enc);
  } else {  // variable frame rate: 30 fps, then slower with jitter
    double t = 0;
    for (int k = 0; k < spec.n_frames; ++k) {
      spec.frame_times_s.push_back(t);
      t += k < 30 ? 1 / 30.0 : 1 / 20.0 + (k % 3 - 1) * 4e-3;
    }
    enc.ticks_per_s = 90000;
    truth = video::testing::write_video(spec, video_path, enc);
  }
  store::Database db = store::Database::open(dir / "s.sqlite");
  store::put_run(db, store::RunRecord{"r", "free_swing", {}, video_path, {}, {}, {}, {}});
  const auto decoded = video::run_decode(db, "r");
  EXPECT_EQ(decoded.frames, c.n_shown) << decoded.message;
  const auto run = store::get_run(db, "r");
  EXPECT_EQ(run->video->width, spec.width);
  EXPECT_EQ(run->video->height, spec.height);
  const auto tracked = run_track(db, "r");
  EXPECT_EQ(tracked.frames, c.n_shown) << tracked.message;
  const auto dets = store::get_detections(db, "r");
  ASSERT_EQ(dets.size(), static_cast<size_t>(c.n_shown));
  const double t0 = truth.t_s[c.first_shown];
  int bad = 0;
  for (size_t i = 0; i < dets.size() && bad < 3; ++i) {
    const size_t k = c.first_shown + i;
    EXPECT_EQ(dets[i].frame, static_cast<std::int64_t>(i));
    EXPECT_NEAR(dets[i].t_s, truth.t_s[k] - t0, 1e-4) << i;
    if (dets[i].status != "ok" || std::hypot(*dets[i].cx_px - truth.centre_px[k].x,
                                             *dets[i].cy_px - truth.centre_px[k].y) > 1.0) {
      ++bad;
      ADD_FAILURE() << c.name << " frame " << i << ": " << dets[i].status << " at ("
                    << dets[i].cx_px.value_or(NAN) << ", " << dets[i].cy_px.value_or(NAN)
                    << "), truth (" << truth.centre_px[k].x << ", " << truth.centre_px[k].y << ")";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Files, RecordedVideoTrackTest,
                         ::testing::Values(RecordedCase{"trimmed", 8, 70},
                                           RecordedCase{"portrait", 0, 60},
                                           RecordedCase{"vfr", 0, 60}),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace windbob::vision
