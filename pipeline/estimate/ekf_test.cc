// The EKF and its RTS smoother against simulated truth: the paper's Fig. 7
// demo, steady winds with noisy angles, gusts, missing frames, and the
// consistency of its own uncertainty.

#include "pipeline/estimate/ekf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <boost/math/distributions/chi_squared.hpp>

#include "pipeline/estimate/rts_smoother.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/estimate/still_noise.h"

namespace windbob::estimate {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kNoise = 0.02 * kDeg;  // tracked-angle noise of good 1080p video

struct Stats {
  double mean = 0, std = 0;
};
Stats last_seconds(const WindSeries& s, double seconds) {
  const double t0 = s.t_s.back() - seconds;
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.t_s[k] >= t0) {
      sum += s.wind_m_s[k];
      sum2 += s.wind_m_s[k] * s.wind_m_s[k];
      ++n;
    }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1)))};
}

// First time after which |W − truth| stays within `fraction` of the truth.
double settling_time_s(const WindSeries& s, const std::vector<double>& truth, double fraction) {
  double t = s.t_s.front();
  for (std::size_t k = 0; k < s.size(); ++k)
    if (std::abs(s.wind_m_s[k] - truth[k]) > fraction * std::abs(truth[k])) t = s.t_s[k];
  return t;
}

TEST(Ekf, Fig7DemoConvergesWithinOneSecondAndStays) {
  // The paper's demo: ball at rest, W = 4.35 m/s from t = 0, filter told 2.5.
  for (double noise : {0.0, kNoise}) {
    SimulationSpec spec;
    spec.wind = reference::steady_wind({4.35, 0});
    spec.duration_s = 30;
    spec.theta_noise_rad = noise;
    spec.seed = 7;
    const SimulatedRun run = simulate_history(spec);
    EkfOptions o;
    o.initial_wind_m_s = 2.5;
    o.measurement_noise_rad = std::max(noise, 1e-5);  // no still start in this demo
    const WindSeries s = ekf_wind(run.history, run_ekf(spec.params, run.history, o));
    const double t = settling_time_s(s, run.true_wind_m_s, 0.02);
    RecordProperty("settling_time_s_noise_" + std::to_string(noise), std::to_string(t));
    std::printf("Fig. 7 demo, noise %.3g rad: within 2%% of 4.35 m/s from t = %.3f s\n", noise, t);
    EXPECT_LT(t, 1.0) << "noise " << noise;
  }
}

class EkfSteady : public ::testing::TestWithParam<double> {};

TEST_P(EkfSteady, LastTenSecondsWithinOnePercentAndQuiet) {
  const double W = GetParam();
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({W, 0}, 2.0, 1.0);  // still start, then the blower
  spec.duration_s = 60;
  spec.theta_noise_rad = kNoise;
  spec.seed = static_cast<std::uint32_t>(100 * W);
  const SimulatedRun run = simulate_history(spec);
  const EkfPass pass = run_ekf(spec.params, run.history);  // R from the still start
  EXPECT_NEAR(pass.measurement_noise_rad / kNoise, 1.0, 0.35);
  std::printf("W = %.2f: angle noise %.3g rad from %s (truth %.3g)\n", W,
              pass.measurement_noise_rad, pass.measurement_noise_source.c_str(), kNoise);
  const Stats f = last_seconds(ekf_wind(run.history, pass), 10);
  const Stats sm = last_seconds(smoothed_wind(run.history, rts_smooth(pass)), 10);
  std::printf("W = %.2f: ekf mean %.4f std %.4f; smoothed mean %.4f std %.4f (m/s)\n", W, f.mean,
              f.std, sm.mean, sm.std);
  EXPECT_NEAR(f.mean, W, 0.01 * W);
  EXPECT_LE(f.std, 0.05);
  EXPECT_NEAR(sm.mean, W, 0.01 * W);
  EXPECT_LE(sm.std, 0.05);
}
INSTANTIATE_TEST_SUITE_P(Throttles, EkfSteady, ::testing::Values(1.35, 2.4, 3.5, 4.35, 5.5, 6.7));

TEST(Ekf, InnovationsAreConsistentWithTheirPredictedVariance) {
  // With the process noise the truth really has (none: a steady wind), the
  // normalised innovation squared is χ²₁ per frame, mean 1.
  double nis = 0;
  int n = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    SimulationSpec spec;
    spec.wind = reference::steady_wind({3.0, 0});
    spec.duration_s = 60;
    spec.theta_noise_rad = kNoise;
    spec.seed = seed;
    const SimulatedRun run = simulate_history(spec);
    EkfOptions o;
    o.measurement_noise_rad = kNoise;
    o.accel_noise_rad2_s3 = 1e-7;
    o.wind_walk_m2_s3 = 1e-6;
    const EkfPass pass = run_ekf(spec.params, run.history, o);
    for (std::size_t k = 5 * 30; k < pass.steps.size(); ++k) {
      const EkfStep& s = pass.steps[k];
      nis += std::pow(s.innovation_rad / s.innovation_sigma_rad, 2);
      ++n;
    }
  }
  EXPECT_NEAR(nis / n, 1.0, 0.1);  // 6600 frames: 1σ of the mean ≈ 0.02
  // mean_nis agrees on one pass (its second half).
  SimulationSpec spec;
  spec.wind = reference::steady_wind({3.0, 0});
  spec.duration_s = 60;
  spec.theta_noise_rad = kNoise;
  const SimulatedRun run = simulate_history(spec);
  EkfOptions o;
  o.measurement_noise_rad = kNoise;
  o.accel_noise_rad2_s3 = 1e-7;
  o.wind_walk_m2_s3 = 1e-6;
  EXPECT_NEAR(mean_nis(run_ekf(spec.params, run.history, o)), 1.0, 0.15);
}

TEST(Ekf, StillStartNoiseEstimateMatchesTheTruth) {
  double worst = 0;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    SimulationSpec spec;
    spec.wind = reference::ramped_wind({3.0, 0}, 2.0, 1.0);
    spec.duration_s = 3;
    spec.theta_noise_rad = kNoise;
    spec.seed = seed;
    const SimulatedRun run = simulate_history(spec);
    worst = std::max(worst, std::abs(still_theta_noise_rad(run.history, 1.5) / kNoise - 1));
  }
  EXPECT_LT(worst, 0.3);  // 45 frames: 1σ ≈ 11 %
}

TEST(Ekf, WithoutAStillStartTheNoiseComesFromTheWholeRun) {
  // The Fig. 7 run: the wind blows from t = 0, so nothing is still; and a run
  // whose first seconds have no angles (the tracker saw no ball there).
  SimulationSpec spec;
  spec.wind = reference::steady_wind({4.35, 0});
  spec.duration_s = 60;
  spec.theta_noise_rad = kNoise;
  SimulatedRun run = simulate_history(spec);
  for (std::size_t k = 0; k < 60; ++k) run.history.theta_rad[k] = std::nan("");
  const NoiseEstimate e = theta_noise(run.history, 0, 1.5, 1e-5);
  EXPECT_EQ(e.source, "whole run");
  EXPECT_NEAR(e.sigma_rad / kNoise, 1.0, 0.3);  // an upper bound: the swing adds a little
  const EkfPass pass = run_ekf(spec.params, run.history);
  EXPECT_EQ(pass.measurement_noise_source, "whole run");
  EXPECT_NEAR(last_seconds(ekf_wind(run.history, pass), 10).mean, 4.35, 0.01 * 4.35);
  // Given wins; noise-free data gives a small upper bound (the swing alone).
  EXPECT_EQ(theta_noise(run.history, 1e-3, 1.5, 1e-5).source, "given");
  spec.theta_noise_rad = 0;
  const NoiseEstimate clean = theta_noise(simulate_history(spec).history, 0, 1.5, 1e-5);
  std::printf("noise-free: %.3g rad from %s\n", clean.sigma_rad, clean.source.c_str());
  EXPECT_LT(clean.sigma_rad, 0.1 * kNoise);
}

TEST(Ekf, TracksASlowGustAndTheSmootherDoesBetter) {
  SimulationSpec spec;
  const auto gust = [](double t) {
    const double ramp = t < 2   ? 0.0
                        : t < 3 ? 0.5 - 0.5 * std::cos(std::numbers::pi * (t - 2))
                                : 1.0;
    return Eigen::Vector2d(ramp * (4.0 + 0.3 * std::sin(2 * std::numbers::pi * 0.1 * t)), 0);
  };
  spec.wind = gust;
  spec.duration_s = 40;
  spec.theta_noise_rad = kNoise;
  const SimulatedRun run = simulate_history(spec);
  const EkfPass pass = run_ekf(spec.params, run.history);
  const WindSeries f = ekf_wind(run.history, pass);
  const WindSeries sm = smoothed_wind(run.history, rts_smooth(pass));
  double ef = 0, es = 0, true_mean = 0, est_mean = 0;
  int n = 0;
  for (std::size_t k = 10 * 30; k < f.size(); ++k) {
    ef += std::pow(f.wind_m_s[k] - run.true_wind_m_s[k], 2);
    es += std::pow(sm.wind_m_s[k] - run.true_wind_m_s[k], 2);
    if (f.t_s[k] >= f.t_s.back() - 10) {
      true_mean += run.true_wind_m_s[k];
      est_mean += f.wind_m_s[k];
      ++n;
    }
  }
  std::printf("gust: rms error ekf %.4f, smoothed %.4f m/s\n", std::sqrt(ef / (f.size() - 300)),
              std::sqrt(es / (f.size() - 300)));
  EXPECT_LT(std::sqrt(ef / (f.size() - 300)), 0.1);
  EXPECT_LT(es, ef);
  EXPECT_NEAR(est_mean / n, true_mean / n, 0.1);
  // The smoother ends where the filter ends.
  EXPECT_DOUBLE_EQ(sm.wind_m_s.back(), f.wind_m_s.back());
}

// Gusts as the synthetic blower makes them: an Ornstein–Uhlenbeck process
// (3 % RMS of the mean, 0.3 s correlation) on a 5 ms grid, scaled by the ramp.
reference::WindFn turbulent_wind(double mean_m_s, double intensity, std::uint32_t seed) {
  const double dt = 0.005, tau = 0.3, rms = intensity * mean_m_s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  auto gust = std::make_shared<std::vector<double>>(1, 0.0);
  const double a = std::exp(-dt / tau), b = rms * std::sqrt(1 - a * a);
  for (int i = 0; i < 70 / dt; ++i) gust->push_back(a * gust->back() + b * n(rng));
  return [=](double t) {
    const double ramp = t < 2   ? 0.0
                        : t < 3 ? 0.5 - 0.5 * std::cos(std::numbers::pi * (t - 2))
                                : 1.0;
    const double x = std::clamp(t / dt, 0.0, static_cast<double>(gust->size() - 2));
    const std::size_t i = static_cast<std::size_t>(x);
    const double g = (*gust)[i] + (x - i) * ((*gust)[i + 1] - (*gust)[i]);
    return Eigen::Vector2d(ramp * (mean_m_s + g), 0);
  };
}

TEST(Ekf, MildTurbulenceMeanWithinATenthOfTheTrueMean) {
  for (double W : {1.35, 4.0, 6.7}) {
    SimulationSpec spec;
    spec.wind = turbulent_wind(W, 0.03, static_cast<std::uint32_t>(10 * W));
    spec.duration_s = 60;
    spec.theta_noise_rad = kNoise;
    const SimulatedRun run = simulate_history(spec);
    const EkfPass pass = run_ekf(spec.params, run.history);
    const Stats f = last_seconds(ekf_wind(run.history, pass), 10);
    WindSeries truth = ekf_wind(run.history, pass);
    truth.wind_m_s = run.true_wind_m_s;
    const Stats t = last_seconds(truth, 10);
    std::printf("turbulence 3 %% at %.2f m/s: true mean %.3f std %.3f; ekf mean %.3f std %.3f\n", W,
                t.mean, t.std, f.mean, f.std);
    EXPECT_NEAR(f.mean, t.mean, 0.1) << W;
    // The filter follows the gusts it can see, so its scatter is of the same order.
    EXPECT_LT(f.std, 2 * t.std + 0.02) << W;
  }
}

TEST(Ekf, PredictsThroughMissingFramesWithGrowingUncertainty) {
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({4.0, 0}, 2.0, 1.0);
  spec.duration_s = 40;
  spec.theta_noise_rad = kNoise;
  SimulatedRun run = simulate_history(spec);
  std::mt19937 rng(9);
  std::bernoulli_distribution drop(0.1);
  for (std::size_t k = 30; k < run.history.size(); ++k)
    if (drop(rng)) run.history.theta_rad[k] = std::nan("");
  const std::size_t gap_begin = 25 * 30, gap_end = 26 * 30;  // a 1 s loss of the ball
  for (std::size_t k = gap_begin; k < gap_end; ++k) run.history.theta_rad[k] = std::nan("");
  const EkfPass pass = run_ekf(spec.params, run.history);
  const WindSeries f = ekf_wind(run.history, pass);
  for (std::size_t k = 0; k < f.size(); ++k) ASSERT_TRUE(std::isfinite(f.wind_m_s[k])) << k;
  EXPECT_GT(pass.steps[gap_end - 1].P_filt(0, 0), 10 * pass.steps[gap_begin - 1].P_filt(0, 0));
  EXPECT_GT(f.sigma_m_s[gap_end - 1], f.sigma_m_s[gap_begin - 1]);
  EXPECT_NEAR(last_seconds(f, 10).mean, 4.0, 0.04);
  const WindSeries sm = smoothed_wind(run.history, rts_smooth(pass));
  EXPECT_LT(sm.sigma_m_s[gap_begin + 15], f.sigma_m_s[gap_begin + 15]);
}

// 20 s of a wind ramped to 3 m/s over 2–3 s, angles with good video's noise.
SimulationSpec steady_3_m_s() {
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({3.0, 0}, 2.0, 1.0);
  spec.duration_s = 20;
  spec.theta_noise_rad = kNoise;
  return spec;
}

TEST(Ekf, GateRejectsATrackingGlitch) {
  const SimulationSpec spec = steady_3_m_s();
  SimulatedRun run = simulate_history(spec);
  run.history.theta_rad[400] += 0.2;  // the tracker jumped to a pink object
  EkfOptions o;
  o.gate_sigma = 6;
  const WindSeries f = ekf_wind(run.history, run_ekf(spec.params, run.history, o));
  EXPECT_TRUE(f.outlier[400]);
  // While the blower ramps (2–3 s) the filter lags by more than 6σ for a few
  // frames, which the gate's run limit lets through; in steady wind only the
  // glitch is refused.
  int rejected = 0;
  for (std::size_t k = 5 * 30; k < f.size(); ++k) rejected += f.outlier[k];
  EXPECT_EQ(rejected, 1);
  EXPECT_NEAR(f.wind_m_s[401], run.true_wind_m_s[401], 0.05);
}

// A stretch the tracker itself calls poor (its σ far above the run's noise)
// is weighted by that σ: the wind is hardly pulled by the stretch's error,
// where without it the filter follows the error into the wind.
TEST(Ekf, FramesWithTheirOwnLargerSigmaAreWeightedByIt) {
  const SimulationSpec spec = steady_3_m_s();
  SimulatedRun run = simulate_history(spec);
  const std::size_t begin = 400, end = 430;  // a second of poor frames
  const double bias_rad = 0.01, poor_sigma_rad = 0.02;
  AngleHistory poor = run.history;
  for (std::size_t k = begin; k < end; ++k) poor.theta_rad[k] += bias_rad;
  const WindSeries unweighted = ekf_wind(poor, run_ekf(spec.params, poor, {}));
  poor.sigma_theta_rad.assign(poor.size(), std::nan(""));
  for (std::size_t k = begin; k < end; ++k) poor.sigma_theta_rad[k] = poor_sigma_rad;
  const EkfPass pass = run_ekf(spec.params, poor, {});
  EXPECT_EQ(pass.frames_above_floor, static_cast<std::int64_t>(end - begin));
  const WindSeries weighted = ekf_wind(poor, pass);
  const WindSeries plain = ekf_wind(run.history, run_ekf(spec.params, run.history, {}));
  // How far the stretch pulled the wind from the filter that never saw it.
  const double pull_unweighted = std::abs(unweighted.wind_m_s[end] - plain.wind_m_s[end]);
  const double pull_weighted = std::abs(weighted.wind_m_s[end] - plain.wind_m_s[end]);
  std::printf("[per-frame R] wind pulled by the poor stretch: %.4f m/s unweighted, %.4f weighted\n",
              pull_unweighted, pull_weighted);
  EXPECT_GT(pull_unweighted, 0.02);
  // Thirty frames half a σ off are still evidence: the pull shrinks, not to 0.
  EXPECT_LT(pull_weighted, 0.3 * pull_unweighted);
  // A σ below the run's own noise changes nothing: R has that floor.
  AngleHistory fine = run.history;
  fine.sigma_theta_rad.assign(fine.size(), 0.1 * kNoise);
  const EkfPass floor_pass = run_ekf(spec.params, fine, {});
  EXPECT_EQ(floor_pass.frames_above_floor, 0);
  const WindSeries floored = ekf_wind(fine, floor_pass);
  for (std::size_t k = 0; k < plain.size(); k += 50)
    EXPECT_EQ(plain.wind_m_s[k], floored.wind_m_s[k]);
}

TEST(Ekf, NoMeasuredFrameIsAnError) {
  AngleHistory h;
  h.frame = {0, 1};
  h.t_s = {0, 0.1};
  h.theta_rad = {std::nan(""), std::nan("")};
  EXPECT_THROW(run_ekf(model::ParamsD{}, h), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::estimate

namespace windbob::estimate {
namespace {

// The tracker's error on the still ball is far below its error once the ball
// moves (quarter-scale video: 0.0006° against ≈ 0.03°). A filter told the
// still ball's noise is overconfident: its mean NIS lies far above the χ² band
// of a consistent filter. Measured on the moving ball, R puts it inside.
TEST(Ekf, NoiseOfTheMovingBallMakesTheFilterConsistent) {
  const double still_noise = 1e-5, moving_noise = 5e-4;  // rad
  // The mean of N NIS values of a consistent filter is χ²_N / N.
  const auto band = [](const EkfPass& pass) {
    int n = 0;
    for (std::size_t k = pass.steps.size() / 2; k < pass.steps.size(); ++k)
      n += pass.steps[k].measured ? 1 : 0;
    const boost::math::chi_squared chi2(n);
    return std::pair{boost::math::quantile(chi2, 0.025) / n,
                     boost::math::quantile(chi2, 0.975) / n};
  };
  int inside = 0;
  const int seeds = 8;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    // Still for 3 s, a 1 s ramp to 3.3 m/s with 3 % gusts.
    const reference::WindFn gusts = turbulent_wind(3.3, 0.03, seed);
    const reference::WindFn ramp = reference::ramped_wind({1.0, 0}, 3.0, 1.0);
    SimulationSpec spec;
    spec.wind = [gusts, ramp](double t) -> Eigen::Vector2d { return gusts(t) * ramp(t).x(); };
    spec.duration_s = 12;
    SimulatedRun run = simulate_history(spec);
    std::mt19937 rng(seed);
    std::normal_distribution<double> unit(0, 1);
    for (std::size_t k = 0; k < run.history.size(); ++k)
      run.history.theta_rad[k] +=
          (run.history.t_s[k] < 3.0 ? still_noise : moving_noise) * unit(rng);

    EkfOptions told_still;
    told_still.measurement_noise_rad = still_theta_noise_rad(run.history, 1.5);
    ASSERT_NEAR(told_still.measurement_noise_rad, still_noise, 0.3 * still_noise);
    const EkfPass before = run_ekf(spec.params, run.history, told_still);
    const EkfPass after = run_ekf(spec.params, run.history);
    const auto [lo, hi] = band(after);
    std::printf(
        "seed %u: mean NIS told the still ball's noise %.1f, the moving ball's %.2f "
        "(%s, %.3g rad); 95 %% band [%.2f, %.2f]\n",
        seed, mean_nis(before), mean_nis(after), after.measurement_noise_source.c_str(),
        after.measurement_noise_rad, lo, hi);
    EXPECT_GT(mean_nis(before), hi) << seed;
    EXPECT_EQ(after.measurement_noise_source, "moving ball") << seed;
    EXPECT_NEAR(after.measurement_noise_rad, moving_noise, 0.2 * moving_noise) << seed;
    EXPECT_NEAR(after.measurement_noise_still_rad, still_noise, 0.3 * still_noise) << seed;
    inside += mean_nis(after) >= lo && mean_nis(after) <= hi ? 1 : 0;
  }
  EXPECT_GE(inside, seeds - 1);  // a 95 % band: one seed in eight may fall outside
}

}  // namespace
}  // namespace windbob::estimate
