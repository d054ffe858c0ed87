#include "pipeline/store/detections.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

TEST(DetectionsTest, RoundTripKeepsMissingCentresNullAndReplaces) {
  const fs::path p =
      fs::temp_directory_path() / ("windbob_det_" + std::to_string(::getpid()) + ".sqlite");
  fs::remove(p);
  {
    Database db = Database::open(p.string());
    put_run(db, RunRecord{"r1", "wind", 30.0, "/v.mp4", {}, {}, {}, {}});
    std::vector<Detection> dets(3);
    for (int i = 0; i < 3; ++i) {
      dets[i].frame = i;
      dets[i].t_s = i / 30.0;
    }
    dets[0].cx_px = 10.25;
    dets[0].cy_px = 20.5;
    dets[0].radius_px = 7.75;
    dets[0].score = 0.9;
    dets[0].status = "ok";
    dets[0].sigma_px = 0.0125;
    dets[1].status = "occluded";
    replace_detections(db, "r1", dets);
    replace_detections(db, "r1", dets);  // a rerun replaces, never appends
    const auto got = get_detections(db, "r1");
    ASSERT_EQ(got.size(), 3u);
    EXPECT_DOUBLE_EQ(*got[0].cx_px, 10.25);
    EXPECT_DOUBLE_EQ(*got[0].radius_px, 7.75);
    EXPECT_DOUBLE_EQ(*got[0].sigma_px, 0.0125);
    EXPECT_FALSE(got[1].sigma_px.has_value());
    // Kinematics reads the centre's σ with the centre.
    const auto balls = tracked_balls(db, "r1");
    ASSERT_EQ(balls.size(), 3u);
    EXPECT_DOUBLE_EQ(*balls[0].sigma_px, 0.0125);
    EXPECT_FALSE(balls[2].sigma_px.has_value());
    replace_kinematics(db, "r1",
                       {{.frame = 0, .t_s = 0, .theta_rad = 0.1, .sigma_theta_rad = 2e-5},
                        {.frame = 1, .t_s = 1 / 30.0}});
    const auto k = get_kinematics(db, "r1");
    ASSERT_EQ(k.size(), 2u);
    EXPECT_DOUBLE_EQ(*k[0].sigma_theta_rad, 2e-5);
    EXPECT_FALSE(k[1].sigma_theta_rad.has_value());
    EXPECT_EQ(got[1].status, "occluded");
    EXPECT_FALSE(got[1].cx_px.has_value());
    EXPECT_EQ(got[2].status, "lost");
    EXPECT_NEAR(got[2].t_s, 2 / 30.0, 1e-12);

    Detection bad;
    bad.status = "maybe";
    EXPECT_THROW(replace_detections(db, "r1", {bad}), StoreError);

    put_tracking_settings(
        db, "r1", TrackingSettings{"auto", {150, 80, 60}, {5, 255, 255}, "libav:h264", "{}"});
    const auto s = get_tracking_settings(db, "r1");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->colour_source, "auto");
    EXPECT_DOUBLE_EQ(s->hsv_low[0], 150);
    EXPECT_DOUBLE_EQ(s->hsv_high[0], 5);
    EXPECT_FALSE(get_tracking_settings(db, "nope"));
  }
  fs::remove(p);
  fs::remove(p.string() + "-wal");
  fs::remove(p.string() + "-shm");
}

}  // namespace
}  // namespace windbob::store
