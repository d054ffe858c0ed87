#include "pipeline/video/decode_stage.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/core/error.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"

namespace windbob::video {
namespace {

using testing::ScratchDir;

testing::ClipSpec clip(int n) {
  testing::ClipSpec s;
  s.width = 160;
  s.height = 96;
  s.n_frames = n;
  s.radius_px = 8;
  s.centre_px = [](double t) { return cv::Point2d(40 + 60 * t, 48); };
  return s;
}

TEST(DecodeStageTest, StoresTimelineSkipsWhenFreshAndKeepsResultsOnBadInput) {
  ScratchDir dir;
  const std::string video = dir / "run.mp4";
  testing::write_mp4(clip(36), video);
  store::Database db = store::Database::open(dir / "s.sqlite");
  store::put_run(db, store::RunRecord{"w20", "wind", 20.0, video, {}, {}, {}, {}});

  const StageSummary first = run_decode(db, "w20");
  EXPECT_FALSE(first.skipped);
  EXPECT_EQ(first.frames, 36);
  auto run = store::get_run(db, "w20");
  ASSERT_TRUE(run->video);
  EXPECT_EQ(run->video->n_frames, 36);
  EXPECT_NEAR(run->video->fps, 30, 1e-6);
  EXPECT_EQ(store::get_frames(db, "w20").size(), 36u);
  const std::string checksum = run->video->checksum;

  EXPECT_TRUE(run_decode(db, "w20").skipped);
  DecodeOptions force;
  force.force = true;
  EXPECT_FALSE(run_decode(db, "w20", force).skipped);

  // The video is replaced by a truncated copy: a clear error, the stored
  // timeline of the good video stays, the failure is recorded.
  testing::write_mp4(clip(60), dir / "long.mp4", 16, true);
  testing::truncate_copy(dir / "long.mp4", video, 0.5);
  try {
    run_decode(db, "w20");
    ADD_FAILURE() << "truncated video accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), video);
  }
  run = store::get_run(db, "w20");
  EXPECT_EQ(run->video->n_frames, 36);
  EXPECT_EQ(run->video->checksum, checksum);
  EXPECT_EQ(store::get_frames(db, "w20").size(), 36u);
  const auto runs = store::list_stage_runs(db);
  EXPECT_EQ(runs.back().status, "failed");
  EXPECT_NE(runs.back().message->find("truncated"), std::string::npos);

  EXPECT_THROW(run_decode(db, "nope"), InputError);
}

}  // namespace
}  // namespace windbob::video
