// Round trips of the estimation tables (schemas 004, 007): NULLs stay NULL,
// series are replaced not appended, method order is the paper's, deletion
// cascades, and a second model's rows sit beside the base ones.

#include "pipeline/store/estimates.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

class EstimatesStoreTest : public test_support::ScratchDirTest {
 protected:
  void SetUp() override {
    db_.emplace(Database::open(scratch_.file("s.sqlite")));
    put_run(*db_, {"w30", "wind", 30.0, "/v/w30.mp4", {}, {}, {}, {}});
    put_run(*db_, {"w60", "wind", 60.0, "/v/w60.mp4", {}, {}, {}, {}});
  }
  std::optional<Database> db_;  // closed before scratch_ goes
};

TEST_F(EstimatesStoreTest, EstimatesRoundTripAndAreReplaced) {
  const Database& db = *db_;
  EstimateInfo info{"w30", "ekf", std::nullopt, 7, "{}", "{\"q\":1}", 3, 2, 1};
  replace_estimates(db, info,
                    {{0, 0.0, 1.5, 0.2, 1e-4, false},
                     {1, 1.0 / 30, std::nullopt, std::nullopt, std::nullopt, false},
                     {2, 2.0 / 30, 1.6, 0.1, -3e-4, true}});
  auto rows = get_estimates(db, "w30", "ekf");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(*rows[0].wind_m_s, 1.5);
  EXPECT_FALSE(rows[1].wind_m_s || rows[1].sigma_m_s || rows[1].residual);
  EXPECT_TRUE(rows[2].outlier);
  EXPECT_DOUBLE_EQ(*rows[2].residual, -3e-4);
  const auto got = get_estimate_info(db, "w30", "ekf");
  ASSERT_TRUE(got);
  EXPECT_EQ(*got->fit_id, 7);
  EXPECT_FALSE(got->stage_run_id);
  EXPECT_EQ(got->options_json, "{\"q\":1}");
  EXPECT_EQ(got->n_outliers, 1);

  replace_estimates(db, info, {{5, 0.5, 2.0, 0.1, std::nullopt, false}});
  rows = get_estimates(db, "w30", "ekf");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].frame, 5);

  for (const char* m : {"ekf_smoothed", "dynamic", "equilibrium"})
    replace_estimates(db, {"w30", m, {}, {}, "{}", "{}", 0, 0, 0}, {});
  EXPECT_EQ(estimate_methods(db, "w30"),
            (std::vector<std::string>{"equilibrium", "dynamic", "ekf", "ekf_smoothed"}));
  // The method name is checked by the schema.
  EXPECT_THROW(replace_estimates(db, {"w30", "guess", {}, {}, "{}", "{}", 0, 0, 0},
                                 {{0, 0.0, 1.0, 0.1, {}, false}}),
               StoreError);

  db.exec("DELETE FROM run WHERE run_id = 'w30'");
  EXPECT_TRUE(get_estimates(db, "w30", "ekf").empty());
  EXPECT_FALSE(get_estimate_info(db, "w30", "ekf"));
}

TEST_F(EstimatesStoreTest, AnemometerSummariesAndCalibrationRoundTrip) {
  const Database& db = *db_;
  replace_anemometer(db, "w30", {"/logs/w30.csv", "km_h", false}, {{0.0, 2.0}, {1.0, 2.5}});
  replace_anemometer(db, "w30", {"/logs/w30.csv", "km_h", false}, {{0.0, 2.1}});
  const auto a = get_anemometer(db, "w30");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].speed_m_s, 2.1);
  replace_anemometer(db, "w60", {std::nullopt, "m/s", false}, {{std::nullopt, 4.3}});
  EXPECT_FALSE(get_anemometer(db, "w60")[0].t_s);

  SummaryRecord s60{"w60", "ekf",        10, 50,   60,   4.3,   0.05, 301,
                    4.2,   std::nullopt, 1,  0.01, 0.02, 0.025, 0.03};
  SummaryRecord s30{"w30",        "ekf_smoothed", 10, 50, 60, 2.3, 0.01, 301,
                    std::nullopt, std::nullopt,   0,  {}, {}, {},  {}};
  SummaryRecord s30b{"w30", "equilibrium", 10,  50, 60, std::nullopt, std::nullopt,
                     0,     2.1,           0.1, 11, {}, {},           {},
                     {}};
  CalibrationRecord c{"ekf", 10, 2, 0.075, std::nullopt, 0.5, std::nullopt, std::nullopt, 0.0};
  replace_summaries(db, {s60, s30, s30b}, {c});
  auto got = list_summaries(db);
  ASSERT_EQ(got.size(), 3u);
  // By throttle, then method.
  EXPECT_EQ(got[0].run_id, "w30");
  EXPECT_EQ(got[0].method, "equilibrium");
  EXPECT_FALSE(got[0].mean_m_s);
  EXPECT_DOUBLE_EQ(*got[0].anemometer_std_m_s, 0.1);
  EXPECT_EQ(got[1].method, "ekf_smoothed");
  EXPECT_EQ(got[2].run_id, "w60");
  EXPECT_EQ(got[2].n, 301);
  EXPECT_FALSE(got[2].anemometer_std_m_s);
  EXPECT_DOUBLE_EQ(*got[2].u_model_m_s, 0.02);
  EXPECT_DOUBLE_EQ(*got[2].u_angle_m_s, 0.025);
  EXPECT_DOUBLE_EQ(*got[2].u_m_s, 0.03);
  EXPECT_FALSE(got[1].u_m_s);
  const auto cal = list_calibrations(db);
  ASSERT_EQ(cal.size(), 1u);
  EXPECT_DOUBLE_EQ(cal[0].slope_m_s_per_pct, 0.075);
  EXPECT_FALSE(cal[0].slope_sigma_m_s_per_pct);
  // A rerun replaces everything.
  replace_summaries(db, {s60}, {});
  EXPECT_EQ(list_summaries(db).size(), 1u);
  EXPECT_TRUE(list_calibrations(db).empty());
}

TEST_F(EstimatesStoreTest, ModelsSitSideBySide) {
  const Database& db = *db_;
  const std::string diag = "base + wind_shear";
  EstimateInfo base{"w30", "ekf", {}, 1, "{}", "{}", 1, 1, 0};
  EstimateInfo other = base;
  other.model = diag;
  other.fit_id = 2;
  replace_estimates(db, base, {{0, 0.0, 2.0, 0.1, {}, false}});
  replace_estimates(db, other, {{0, 0.0, 2.2, 0.1, {}, false}});
  EXPECT_DOUBLE_EQ(*get_estimates(db, "w30", "ekf")[0].wind_m_s, 2.0);
  EXPECT_DOUBLE_EQ(*get_estimates(db, "w30", "ekf", diag)[0].wind_m_s, 2.2);
  EXPECT_EQ(*get_estimate_info(db, "w30", "ekf", diag)->fit_id, 2);
  EXPECT_EQ(get_estimate_info(db, "w30", "ekf", diag)->model, diag);

  SummaryRecord s{"w30", "ekf", 10, 50, 60, 2.0, 0.05, 301, 2.3, 0.1, 10, {}, {}, {}, {}};
  CalibrationRecord c{"ekf", 10, 2, 0.075, std::nullopt, 0.5, std::nullopt, std::nullopt, 0.0};
  replace_summaries(db, {s}, {c});
  s.mean_m_s = 2.2;
  c.slope_m_s_per_pct = 0.08;
  replace_summaries(db, {s}, {c}, diag);
  EXPECT_EQ(estimate_models(db), (std::vector<std::string>{"base", diag}));
  EXPECT_EQ(diagnosed_estimate_model(db), diag);
  EXPECT_DOUBLE_EQ(*list_summaries(db)[0].mean_m_s, 2.0);
  EXPECT_DOUBLE_EQ(*list_summaries(db, diag)[0].mean_m_s, 2.2);
  EXPECT_EQ(list_summaries(db, diag)[0].model, diag);
  EXPECT_DOUBLE_EQ(list_calibrations(db, diag)[0].slope_m_s_per_pct, 0.08);
  // Rewriting the base summaries leaves the other model's alone.
  replace_summaries(db, {}, {});
  EXPECT_TRUE(list_summaries(db).empty());
  EXPECT_EQ(list_summaries(db, diag).size(), 1u);

  delete_non_base_estimates(db);
  EXPECT_EQ(estimate_models(db), (std::vector<std::string>{"base"}));
  EXPECT_EQ(diagnosed_estimate_model(db), "");
  EXPECT_TRUE(get_estimates(db, "w30", "ekf", diag).empty());
  EXPECT_TRUE(list_calibrations(db, diag).empty());
  EXPECT_EQ(get_estimates(db, "w30", "ekf").size(), 1u);
}

}  // namespace
}  // namespace windbob::store
