// The dynamic estimator against simulated truth: exact on noise-free data, its
// σ honest on noisy θ̈, and its residual flagging frames the model cannot explain.

#include "pipeline/estimate/dynamic_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/estimate/simulated_history.h"
#include "pipeline/signal/derivatives.h"

namespace windbob::estimate {
namespace {

TEST(DynamicEstimator, ExactOnNoiseFreeDataThroughTheRamp) {
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({4.35, 0}, 1.0, 1.0);
  spec.duration_s = 15;
  const SimulatedRun run = simulate_history(spec);
  DynamicOptions o;
  o.window_half_width = 0;  // the wind changes during the ramp: one frame each
  const WindSeries s = estimate_dynamic(spec.params, run.history, o);
  int checked = 0;
  double worst = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (run.true_wind_m_s[k] < 0.5) continue;  // W is unobservable at rest in still air
    worst = std::max(worst, std::abs(s.wind_m_s[k] - run.true_wind_m_s[k]));
    ++checked;
  }
  EXPECT_GT(checked, 380);
  EXPECT_LT(worst, 1e-6);
}

TEST(DynamicEstimator, WindowedSolveExactForSteadyWindAndSwingFromAnAngle) {
  SimulationSpec spec;
  spec.wind = reference::steady_wind({2.4, 0});
  spec.theta0_rad = -0.4;  // a big swing through both sides
  spec.duration_s = 10;
  const SimulatedRun run = simulate_history(spec);
  const WindSeries s = estimate_dynamic(spec.params, run.history);
  double worst = 0;
  for (std::size_t k = 0; k < s.size(); ++k) worst = std::max(worst, std::abs(s.wind_m_s[k] - 2.4));
  EXPECT_LT(worst, 1e-6);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_LT(s.residual[k], 1e-6);
    EXPECT_FALSE(s.outlier[k]);
  }
}

TEST(DynamicEstimator, NoisyAccelerationSigmaIsHonestAndSpikesAreFlagged) {
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({4.0, 0}, 2.0, 1.0);
  spec.duration_s = 30;
  SimulatedRun run = simulate_history(spec);
  std::mt19937 rng(5);
  const double noise = 0.05;  // rad/s²
  std::normal_distribution<double> n(0, noise);
  for (double& a : run.history.theta_ddot_rad_s2) a += n(rng);
  for (std::size_t k : {400u, 450u, 500u}) run.history.theta_ddot_rad_s2[k] += 2.0;
  const WindSeries s = estimate_dynamic(spec.params, run.history);
  // σ of θ̈ measured on the still start is the true 0.05 within sampling error.
  double z2 = 0, mean = 0;
  int m = 0, flagged_clean = 0;
  for (std::size_t k = 20 * 30; k < s.size(); ++k) {  // last 10 s, away from spikes
    const double e = s.wind_m_s[k] - run.true_wind_m_s[k];
    z2 += e * e / (s.sigma_m_s[k] * s.sigma_m_s[k]);
    mean += s.wind_m_s[k];
    ++m;
    flagged_clean += s.outlier[k];
  }
  mean /= m;
  // Errors of neighbouring frames share data, so z² averages to ~1 only loosely.
  EXPECT_NEAR(std::sqrt(z2 / m), 1.0, 0.35);
  EXPECT_NEAR(mean, 4.0, 0.01);
  EXPECT_LE(flagged_clean, 2);
  for (std::size_t k : {400u, 450u, 500u}) EXPECT_TRUE(s.outlier[k]) << k;
}

TEST(DynamicEstimator, OnKinematicsFilteredRatesOfNoisyAngles) {
  // What windbob-kinematics hands over: θ̇, θ̈ from 0.02° noisy θ by zero-phase
  // differentiation (5 Hz). Frames the method flags (e.g. filter end effects)
  // are left out, as windbob-summarize does.
  for (double W : {2.4, 4.35, 6.7}) {
    SimulationSpec spec;
    spec.wind = reference::ramped_wind({W, 0}, 3.0, 1.0);
    spec.duration_s = 60;
    spec.theta_noise_rad = 3.5e-4;
    spec.seed = 3;
    SimulatedRun run = simulate_history(spec);
    signal::DerivativeOptions d;
    d.method = signal::DerivativeMethod::zero_phase;
    const signal::Derivatives rates =
        signal::differentiate(run.history.t_s, run.history.theta_rad, d);
    run.history.theta_dot_rad_s = rates.first;
    run.history.theta_ddot_rad_s2 = rates.second;
    const WindSeries s = estimate_dynamic(spec.params, run.history);
    double sum = 0, sum2 = 0;
    int n = 0, flagged = 0;
    for (std::size_t k = 50 * 30; k < s.size(); ++k) {
      if (s.outlier[k] || !std::isfinite(s.wind_m_s[k])) {
        ++flagged;
        continue;
      }
      sum += s.wind_m_s[k];
      sum2 += s.wind_m_s[k] * s.wind_m_s[k];
      ++n;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    std::printf("dynamic on zero-phase rates, W = %.2f: mean %.4f std %.4f, %d flagged\n", W, mean,
                sd, flagged);
    EXPECT_NEAR(mean, W, 0.005 * W);
    EXPECT_LT(sd, 0.05);
    EXPECT_LT(flagged, 10);
  }
}

TEST(DynamicEstimator, MissingFramesHaveNoEstimate) {
  SimulationSpec spec;
  spec.wind = reference::steady_wind({3.0, 0});
  spec.duration_s = 2;
  SimulatedRun run = simulate_history(spec);
  run.history.theta_rad[10] = std::nan("");
  const WindSeries s = estimate_dynamic(spec.params, run.history);
  EXPECT_TRUE(std::isnan(s.wind_m_s[10]));
  EXPECT_NEAR(s.wind_m_s[11], 3.0, 1e-6);
}

}  // namespace
}  // namespace windbob::estimate
