// Schema 012: a version-10 store's planar estimates survive the rebuild of
// `estimate` (their direction is NULL); the 3-D methods, their directions, the
// summaries' direction and the camera pose round-trip; the 3-D methods sort
// after the planar ones.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "pipeline/store/camera_pose.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

TEST(WindDirectionStore, AVersion10StoreKeepsItsEstimatesWithoutDirection) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  const std::string file = (dir / "v10.sqlite").string();
  {
    Database old = Database::open_at_version(file, 10);
    const char* rows =
        "INSERT INTO run (run_id, kind, video_path, throttle_pct) VALUES ('w30', 'wind', "
        "'/v/w30.mp4', 30);"
        "INSERT INTO estimate (run_id, model, method, frame, t_s, wind_m_s, sigma_m_s) "
        "VALUES ('w30', 'base', 'ekf', 7, 0.25, 2.5, 0.1);";
    old.exec(rows);
  }
  {
    Database db = Database::open(file);
    EXPECT_EQ(db.schema_version(), Database::latest_schema_version());
    const auto e = get_estimates(db, "w30", "ekf");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].frame, 7);
    EXPECT_DOUBLE_EQ(*e[0].wind_m_s, 2.5);
    EXPECT_FALSE(e[0].wind_dir_deg);
  }
}

TEST(WindDirectionStore, ThreeDimensionalRowsAndThePoseRoundTrip) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  {
    Database db = Database::open((dir / "s.sqlite").string());
    put_run(db, {"w30", "wind", 30.0, "/v/w30.mp4", {}, {}, {}, {}});
    EstimateInfo info;
    info.run_id = "w30";
    info.params_json = info.options_json = "{}";
    for (const char* method : {"ekf_3d", "equilibrium_3d", "ekf"}) {
      info.method = method;
      EstimateRow r{3, 0.1, 4.5, 0.02, 0.001, false, 20.5, 0.4};
      replace_estimates(db, info, {r});
    }
    EXPECT_EQ(estimate_methods(db, "w30"),
              (std::vector<std::string>{"ekf", "equilibrium_3d", "ekf_3d"}));
    const auto e = get_estimates(db, "w30", "ekf_3d");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_DOUBLE_EQ(*e[0].wind_dir_deg, 20.5);
    EXPECT_DOUBLE_EQ(*e[0].dir_sigma_deg, 0.4);

    SummaryRecord s{"w30", "ekf_3d", 10, 50, 60, 4.5, 0.05, 301, {}, {}, 0, {}, {}, {}, {}};
    s.dir_mean_deg = 19.75;
    s.dir_std_deg = 0.5;
    replace_summaries(db, {s}, {});
    const auto back = list_summaries(db);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_DOUBLE_EQ(*back[0].dir_mean_deg, 19.75);
    EXPECT_DOUBLE_EQ(*back[0].dir_std_deg, 0.5);

    EXPECT_FALSE(get_camera_pose(db, "w30"));
    CameraPoseRecord p;
    p.pan_deg = 1.5;
    p.tilt_deg = -10.25;
    p.pivot_depth_m = 1.3;
    p.tilt_sigma_deg = 0.05;
    p.n_points = 900;
    p.camera_y_m = -1.28;
    put_camera_pose(db, "w30", p);
    const auto q = get_camera_pose(db, "w30");
    ASSERT_TRUE(q);
    EXPECT_DOUBLE_EQ(q->tilt_deg, -10.25);
    EXPECT_DOUBLE_EQ(*q->tilt_sigma_deg, 0.05);
    EXPECT_FALSE(q->pan_sigma_deg);
    EXPECT_EQ(q->n_points, 900);
    EXPECT_EQ(q->source, "free_swing");
    EXPECT_DOUBLE_EQ(q->camera_y_m, -1.28);
    put_camera_pose(db, "w30", std::nullopt);
    EXPECT_FALSE(get_camera_pose(db, "w30"));

    put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
    KinematicsRow k{0, 0.0, 0.1, {}, {}, 0.2, 0.05, -0.01, -0.59};
    replace_kinematics(db, "free", {k});
    const auto kb = get_kinematics(db, "free");
    ASSERT_EQ(kb.size(), 1u);
    EXPECT_DOUBLE_EQ(*kb[0].y_m, -0.01);
    EXPECT_DOUBLE_EQ(*kb[0].z_m, -0.59);
  }
}

}  // namespace
}  // namespace windbob::store
