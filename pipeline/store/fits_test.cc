// Fits round-trip through the store; the newest fit of a model wins.

#include "pipeline/store/fits.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

class FitsTest : public test_support::ScratchDirTest {
 protected:
  std::string path() const { return scratch_.file("s.sqlite"); }
};

FitRecord sample_fit(double cd) {
  FitRecord f;
  f.model = "base";
  f.params = {{"cd", cd, 0.002}, {"length_m", 0.62, std::nullopt}};
  f.cost = 1.5e-4;
  f.residual_rms_rad = 3.5e-4;
  f.params_json = R"({"drag_coefficient": 0.45})";
  f.covariance_params = {"cd", "theta0_rad@free"};
  f.covariance = {{4e-6, 1e-7}, {1e-7, NAN}};
  f.solver_report = "Ceres Solver Report: Iterations: 7";
  f.converged = true;
  f.n_samples = 1200;
  f.cd_theory = 0.41;
  f.reynolds = 8.1e3;
  f.runs = {{"free", 0.0, 40.0, 1200, 3.5e-4, {{"theta0_rad", 1.466, 1e-4}}}};
  return f;
}

TEST_F(FitsTest, RoundTripAndNewestWins) {
  Database db = Database::open(path());
  put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  EXPECT_FALSE(latest_fit(db).has_value());
  const auto id1 = insert_fit(db, sample_fit(0.45));
  const auto id2 = insert_fit(db, sample_fit(0.47));
  EXPECT_GT(id2, id1);
  const auto f = latest_fit(db, "base");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->fit_id, id2);
  ASSERT_NE(f->find("cd"), nullptr);
  EXPECT_DOUBLE_EQ(f->find("cd")->value, 0.47);
  EXPECT_DOUBLE_EQ(*f->find("cd")->sigma, 0.002);
  EXPECT_FALSE(f->find("length_m")->sigma.has_value());
  EXPECT_DOUBLE_EQ(f->residual_rms_rad, 3.5e-4);
  EXPECT_DOUBLE_EQ(f->cost, 1.5e-4);
  ASSERT_EQ(f->covariance.size(), 2u);
  EXPECT_DOUBLE_EQ(f->covariance[0][1], 1e-7);
  EXPECT_TRUE(std::isnan(f->covariance[1][1]));
  EXPECT_EQ(f->covariance_params[1], "theta0_rad@free");
  ASSERT_EQ(f->runs.size(), 1u);
  EXPECT_EQ(f->runs[0].run_id, "free");
  EXPECT_DOUBLE_EQ(f->runs[0].params[0].value, 1.466);
  EXPECT_DOUBLE_EQ(*f->cd_theory, 0.41);
  EXPECT_FALSE(latest_fit(db, "base+added_mass").has_value());
}

}  // namespace
}  // namespace windbob::store
