#include "pipeline/vision/track_stage.h"

#include <gtest/gtest.h>

#include <cmath>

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
  store::put_campaign(db, store::CampaignRecord{"c", dir / "m.json",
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

}  // namespace
}  // namespace windbob::vision
