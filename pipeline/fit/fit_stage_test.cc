// windbob-fit over a store holding simulated kinematics with known C_d.

#include "pipeline/fit/fit_stage.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>

#include "pipeline/core/error.h"
#include "pipeline/fit/test_support.h"
#include "pipeline/model/derived.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::fit {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

class FitStageTest : public test_support::ScratchDirTest {
 protected:
  std::string path() const { return scratch_.file("s.sqlite"); }
};

void put_angles(const store::Database& db, const RunSamples& r) {
  std::vector<store::KinematicsRow> rows;
  for (size_t i = 0; i < r.t_s.size(); ++i)
    rows.push_back({std::lround(r.t_s[i] * 30), r.t_s[i], r.theta_rad[i], {}, {}, {}});
  store::replace_kinematics(db, r.run_id, rows);
}

TEST_F(FitStageTest, FitsDragFromTheFreeSwingAndStoresIt) {
  reference::Physics truth;
  truth.length_m = 0.62;  // string 0.60 m + radius 0.02 m
  truth.drag_coefficient = 0.48;
  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/m.json",
                           R"({"campaign": "c", "apparatus": {"ball_mass_kg": 0.0027,
                               "ball_diameter_m": 0.04, "string_length_m": 0.60}})",
                           ""});
  store::put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  store::put_run(db, {"t40", "wind", 40.0, "/v/t40.mp4", {}, {}, {}, {}});
  testing::SimulatedRun s;
  s.run_id = "free";
  s.theta0_rad = 84 * kDeg;
  s.duration_s = 30;
  s.drop_every = 11;
  put_angles(db, testing::simulate_run_samples(truth, s));

  const FitStageOutcome out = run_fit_stage(db, {});
  EXPECT_FALSE(out.skipped);
  const auto latest = store::latest_fit(db, "base");
  ASSERT_TRUE(latest.has_value());
  EXPECT_EQ(latest->fit_id, out.fit.fit_id);
  ASSERT_NE(latest->find("cd"), nullptr);
  EXPECT_NEAR(latest->find("cd")->value, 0.48, 0.01 * 0.48) << out.message;
  EXPECT_LT(*latest->find("cd")->sigma, 0.005);
  EXPECT_NEAR(latest->residual_rms_rad, 0.02 * kDeg, 0.15 * 0.02 * kDeg);
  // Theory sits beside the fit: the sphere correlation in the free swing's Re range.
  ASSERT_TRUE(latest->cd_theory.has_value());
  EXPECT_GT(*latest->reynolds, 2e3);
  EXPECT_LT(*latest->reynolds, 1e4);
  EXPECT_NEAR(*latest->cd_theory, model::sphere_cd_correlation(*latest->reynolds), 0.05);
  ASSERT_EQ(latest->runs.size(), 1u);  // the wind run has no angles and was not asked for
  EXPECT_EQ(latest->runs[0].run_id, "free");
  EXPECT_EQ(latest->covariance.size(), 3u);  // cd, θ0, θ̇0
  EXPECT_FALSE(latest->solver_report.empty());
}

TEST_F(FitStageTest, NoFreeSwingIsAClearError) {
  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/m.json", R"({"campaign": "c"})", ""});
  store::put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  try {
    run_fit_stage(db, {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("windbob-kinematics"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(store::latest_fit(db).has_value());
}

TEST_F(FitStageTest, BadManifestNamesTheFile) {
  store::Database db = store::Database::open(path());
  store::put_campaign(db, {"c", "/data/m.json", R"({"apparatus": {"ball_mass_kg": -1}})", ""});
  EXPECT_THROW(
      {
        try {
          run_fit_stage(db, {});
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("/data/m.json"), std::string::npos);
          throw;
        }
      },
      InputError);
}

}  // namespace
}  // namespace windbob::fit
