// The trajectory fitter against simulated truth: data from the reference
// simulator (another formulation and integrator than the model the fit uses),
// seeded noise, dropped frames (every 17th missing in the free swing).

#include "pipeline/fit/trajectory_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "pipeline/fit/test_support.h"

namespace windbob::fit {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

RunSamples simulate_samples(const reference::Physics& truth, double theta0_rad, double wind_m_s,
                            double duration_s, double fps, double noise_rad, unsigned seed,
                            int drop_every = 0, double time_scale = 1.0,
                            const std::string& id = "run") {
  testing::SimulatedRun s;
  s.run_id = id;
  s.theta0_rad = theta0_rad;
  s.wind_m_s = wind_m_s;
  s.duration_s = duration_s;
  s.fps = fps;
  s.noise_rad = noise_rad;
  s.seed = seed;
  s.drop_every = drop_every;
  s.time_scale = time_scale;
  return testing::simulate_run_samples(truth, s);
}

TEST(TrajectoryFit, RecoversDragFromAn84DegreeFreeSwing) {
  reference::Physics truth;
  truth.drag_coefficient = 0.47;
  const RunSamples run = simulate_samples(truth, 84 * kDeg, 0.0, 40.0, 30.0, 0.02 * kDeg, 1, 17);
  FitOptions o;
  o.base = testing::base_params_of(truth);
  o.base.drag_coefficient = 0.40;  // start 15 % off
  const FitResult f = fit_trajectories({run}, o);
  const Estimate* cd = f.find("cd");
  ASSERT_NE(cd, nullptr);
  EXPECT_NEAR(cd->value, 0.47, 0.01 * 0.47) << f.brief_report;
  EXPECT_TRUE(f.covariance_ok);
  // The covariance sigma is consistent with the actual error (well within 5 σ)
  // and small against the 1 % target.
  EXPECT_LT(std::abs(cd->value - 0.47), 5 * cd->sigma + 1e-4);
  EXPECT_LT(cd->sigma, 0.002);
  // Residual RMS equals the injected noise: the model explains the rest.
  EXPECT_NEAR(f.residual_rms_rad, 0.02 * kDeg, 0.1 * 0.02 * kDeg);
  EXPECT_NEAR(f.runs[0].values[static_cast<int>(RunParam::theta0)], 84 * kDeg, 0.05 * kDeg);
}

TEST(TrajectoryFit, FitsAFrameRateErrorAndAnExtraTerm) {
  reference::Physics truth;
  truth.drag_coefficient = 0.44;
  truth.linear_damping_kg_s = 2e-5;
  // The camera says 30 fps but runs 1 % faster: stated times are 1 % too long.
  const RunSamples run =
      simulate_samples(truth, 60 * kDeg, 0.0, 30.0, 30.0, 0.02 * kDeg, 2, 0, 1.0 / 1.01);
  FitOptions o;
  o.base = testing::base_params_of(truth);
  o.base.drag_coefficient = 0.45;
  o.free_global = {GlobalParam::cd, GlobalParam::of<model::LinearDamping>(),
                   GlobalParam::time_scale};
  const FitResult f = fit_trajectories({run}, o);
  EXPECT_NEAR(f.time_scale, 1.0 / 1.01, 1e-4) << f.brief_report;
  EXPECT_NEAR(f.params.terms.of<model::LinearDamping>(), 2e-5, 0.1 * 2e-5);
  EXPECT_NEAR(f.params.drag_coefficient, 0.44, 0.01 * 0.44);
}

TEST(TrajectoryFit, FitsPerRunWindAndDragOverSeveralRuns) {
  reference::Physics truth;
  truth.drag_coefficient = 0.46;
  std::vector<RunSamples> runs = {
      simulate_samples(truth, 84 * kDeg, 0.0, 30.0, 30.0, 0.02 * kDeg, 3, 0, 1.0, "free"),
      simulate_samples(truth, 0.0, 3.0, 15.0, 30.0, 0.02 * kDeg, 4, 0, 1.0, "w3"),
      simulate_samples(truth, 0.0, 5.5, 15.0, 30.0, 0.02 * kDeg, 5, 0, 1.0, "w55")};
  FitOptions o;
  o.base = testing::base_params_of(truth);
  o.base.drag_coefficient = 0.42;
  const FitResult f = fit_trajectories(runs, o);
  EXPECT_NEAR(f.params.drag_coefficient, 0.46, 0.005 * 0.46) << f.brief_report;
  ASSERT_NE(f.find("wind_m_s", "w3"), nullptr);
  EXPECT_NEAR(f.find("wind_m_s", "w3")->value, 3.0, 0.01 * 3.0);
  EXPECT_NEAR(f.find("wind_m_s", "w55")->value, 5.5, 0.01 * 5.5);
  EXPECT_NEAR(f.residual_rms_rad, 0.02 * kDeg, 0.15 * 0.02 * kDeg);
}

TEST(TrajectoryFit, RejectsBadInput) {
  RunSamples r;
  r.run_id = "bad";
  r.t_s = {0, 1, 1};
  r.theta_rad = {0, 0, 0};
  EXPECT_THROW(fit_trajectories({r}, FitOptions{}), std::invalid_argument);
  r.t_s = {0, 1};
  r.theta_rad = {0, 0};
  EXPECT_THROW(fit_trajectories({r}, FitOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::fit
