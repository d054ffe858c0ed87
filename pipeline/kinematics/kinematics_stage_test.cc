#include "pipeline/kinematics/kinematics_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "pipeline/config/manifest.h"
#include "pipeline/kinematics/synthetic_track_test_util.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::kinematics {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

// A store holding a campaign whose runs have been "tracked": detections from
// simulated truth through a rolled camera with wind towards image −x.
class KinematicsStageTest : public test_support::ScratchDirTest {
 protected:
  void SetUp() override {
    cam_.roll_rad = 0.8 * kDeg;
    cam_.downwind_sign = -1;
    runs_.push_back(testing::synthetic_run("free", "free_swing", 0, 84 * kDeg, 6, 30, cam_, 1, 0,
                                           /*hold_s=*/0.5));
    runs_.push_back(testing::synthetic_run("w40", "wind", 3.5, 0, 6, 30, cam_, 2));
    runs_.push_back(testing::synthetic_run("w60", "wind", 5.5, 0, 6, 30, cam_, 3));

    campaign::Manifest m;
    m.campaign = "kin";
    m.apparatus.string_length_m = 0.60;  // L = 0.62 m, as simulated
    for (const auto& r : runs_) {
      campaign::Run run;
      run.id = r.track.run_id;
      run.kind = r.track.kind == "wind" ? campaign::RunKind::kWind : campaign::RunKind::kFreeSwing;
      run.video = scratch_.file(run.id + ".mp4");
      m.runs.push_back(run);
    }
    db_ = std::make_unique<store::Database>(store::Database::open(scratch_.file("s.sqlite")));
    store::put_campaign(*db_, {m.campaign, scratch_.file("manifest.json"),
                               campaign::manifest_to_json(m, scratch_.path().string()).dump(), ""});
    for (const auto& r : runs_) {
      store::put_run(*db_, {r.track.run_id, r.track.kind, std::nullopt,
                            scratch_.file(r.track.run_id + ".mp4"), std::nullopt, std::nullopt,
                            std::nullopt, std::nullopt});
      track(r.track);
    }
  }

  // What windbob-track leaves behind: detections and an 'ok' stage run.
  // (Raw SQL only in this test, until the tracker's replace_detections is on main.)
  void track(const RunTrack& t) {
    store::Transaction tx(*db_);
    db_->prepare("DELETE FROM detection WHERE run_id = ?").bind_all(t.run_id).run();
    auto ins = db_->prepare(
        "INSERT INTO detection (run_id, frame, t_s, cx_px, cy_px, radius_px, score, status) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (const auto& s : t.samples) {
      if (s.seen)
        ins.bind_all(t.run_id, s.frame, s.t_s, s.x_px, s.y_px, s.radius_px, 1.0, "ok");
      else
        ins.bind_all(t.run_id, s.frame, s.t_s, std::optional<double>(), std::optional<double>(),
                     std::optional<double>(), std::optional<double>(), "occluded");
      ins.run();
    }
    const auto id = store::begin_stage_run(*db_, kTrackStage, t.run_id, "h", "v");
    store::finish_stage_run(*db_, id, "ok");
    tx.commit();
  }

  testing::SyntheticCamera cam_;
  std::vector<testing::SyntheticRun> runs_;
  std::unique_ptr<store::Database> db_;
};

TEST_F(KinematicsStageTest, StoresAnglesAgainstTruthWithReferenceAndFilter) {
  for (const auto& r : runs_) {
    const auto out = run_kinematics_stage(*db_, r.track.run_id);
    EXPECT_FALSE(out.skipped);
    EXPECT_EQ(out.frames, static_cast<std::int64_t>(r.track.samples.size()));
    const auto rows = store::get_kinematics(*db_, r.track.run_id);
    ASSERT_EQ(rows.size(), r.theta_true_rad.size());
    double ss = 0;
    for (size_t i = 0; i < rows.size(); ++i)
      ss += std::pow(*rows[i].theta_rad - r.theta_true_rad[i], 2);
    EXPECT_LT(std::sqrt(ss / rows.size()) / kDeg, 0.015) << r.track.run_id;
    EXPECT_FALSE(rows[5].phi_rad);
    const auto ref = store::get_reference(*db_, r.track.run_id);
    ASSERT_TRUE(ref);
    EXPECT_EQ(ref->pivot_source, "fit");
    EXPECT_NEAR(ref->pivot_x_px, cam_.pivot_x_px, 0.1);
    EXPECT_NEAR(ref->pivot_y_px, cam_.pivot_y_px, 0.1);
    EXPECT_EQ(ref->downwind_sign, -1);
    EXPECT_NEAR(*ref->pixels_per_m, cam_.pixels_per_m, 0.3);
    const auto f = store::get_kinematics_filter(*db_, r.track.run_id);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->method, "forward_difference_lowpass");
    EXPECT_DOUBLE_EQ(*f->cutoff_hz, 5.0);
    EXPECT_EQ(*f->order_n, 2);
  }
}

TEST_F(KinematicsStageTest, SkipsWhenFreshRedoesWhenAnyTrackOrOptionChanges) {
  EXPECT_FALSE(run_kinematics_stage(*db_, "w40").skipped);
  EXPECT_TRUE(run_kinematics_stage(*db_, "w40").skipped);
  // Another run's newer track changes the shared geometry: stale.
  track(runs_[0].track);
  EXPECT_FALSE(run_kinematics_stage(*db_, "w40").skipped);
  EXPECT_TRUE(run_kinematics_stage(*db_, "w40").skipped);
  KinematicsStageOptions opt;
  opt.filter.cutoff_hz = 3;
  EXPECT_FALSE(run_kinematics_stage(*db_, "w40", opt).skipped);
  EXPECT_EQ(*store::get_kinematics_filter(*db_, "w40")->cutoff_hz, 3.0);
  opt.force = true;
  EXPECT_FALSE(run_kinematics_stage(*db_, "w40", opt).skipped);
}

TEST_F(KinematicsStageTest, FailureKeepsThePreviousResults) {
  run_kinematics_stage(*db_, "w60");
  const auto before = store::get_kinematics(*db_, "w60");
  // Without the free swing's track the pivot cannot be found.
  db_->prepare("UPDATE stage_run SET status = 'failed' WHERE stage = 'track' AND run_id = 'free'")
      .run();
  try {
    run_kinematics_stage(*db_, "w60");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("free swing"), std::string::npos) << e.what();
  }
  const auto after = store::get_kinematics(*db_, "w60");
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after[i].theta_rad, before[i].theta_rad);
  const auto runs = store::list_stage_runs(*db_);
  EXPECT_EQ(runs.back().stage, "kinematics");
  EXPECT_EQ(runs.back().status, "failed");
}

}  // namespace
}  // namespace windbob::kinematics
