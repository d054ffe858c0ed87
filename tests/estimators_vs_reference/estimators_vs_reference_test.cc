// The estimators and the fit on data they did not make: the reference simulator
// (datasets/reference, its own formulation, integrator and effect physics) gives
// the truth, and the pipeline is told a model that is wrong in a known way — a
// drag coefficient off by 2 %, a ball mass off by 4 %, a drag curve or a string
// it does not know about. Each test predicts the error from the force balance
// (an oracle outside the estimator), and checks that the 1σ the filter prints
// covers its error about 68 % of the time over seeds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/diagnose/simulated_campaign.h"
#include "pipeline/estimate/ekf.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/estimate/rts_smoother.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/fit/test_support.h"
#include "pipeline/fit/trajectory_fit.h"

namespace windbob {
namespace {

using estimate::SimulatedRun;
using estimate::SimulationSpec;
using estimate::WindSeries;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kNoise_rad = 0.02 * kDeg;  // tracked-angle noise of good 1080p video

double mean_after(const WindSeries& s, double t0_s) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.t_s[k] >= t0_s && std::isfinite(s.wind_m_s[k])) sum += s.wind_m_s[k], ++n;
  return sum / n;
}

// The wind a base model with drag constant c_told infers from where the ball
// really hangs: c_told W² = m g tan θ_eq (the planar equilibrium, closed form).
double wind_a_base_model_infers_m_s(const model::ParamsD& told, double theta_eq_rad) {
  const double r = told.ball_diameter_m / 2;
  const double c = 0.5 * told.air_density_kg_m3 * told.drag_coefficient * std::numbers::pi * r * r;
  return std::sqrt(told.ball_mass_kg * told.gravity_m_s2 * std::tan(theta_eq_rad) / c);
}

// Filter settings close to how the data were made: the true angle noise, a
// small random walk (enough to follow the blower's one-second ramp), and little
// unmodelled acceleration.
estimate::EkfOptions matched_ekf_options() {
  estimate::EkfOptions o;
  o.measurement_noise_rad = kNoise_rad;
  o.wind_walk_m2_s3 = 1e-6;
  o.accel_noise_rad2_s3 = 1e-7;
  return o;
}

TEST(EstimatorsVsReference, BothSidesDescribeTheSameStandardBall) {
  // The tests below differ truth from what the estimator is told on purpose;
  // everywhere else they must agree, so their defaults are checked here.
  const reference::Physics truth;
  const model::ParamsD told;
  EXPECT_EQ(truth.mass_kg, told.ball_mass_kg);
  EXPECT_EQ(truth.diameter_m, told.ball_diameter_m);
  EXPECT_EQ(truth.length_m, told.length_m);
  EXPECT_EQ(truth.air_density_kg_m3, told.air_density_kg_m3);
  EXPECT_EQ(truth.air_viscosity_pa_s, told.air_viscosity_pa_s);
  EXPECT_EQ(truth.gravity_m_s2, told.gravity_m_s2);
  EXPECT_EQ(truth.drag_coefficient, told.drag_coefficient);
}

// A model error the estimators cannot see biases all of them alike, by what the
// force balance predicts; with the truth told they are unbiased.
struct MismatchCase {
  const char* name;
  void (*make_truth)(reference::Physics&);
};

class Mismatch : public ::testing::TestWithParam<MismatchCase> {};

TEST_P(Mismatch, EveryEstimatorIsBiasedAsTheForceBalancePredicts) {
  for (double W : {2.4, 5.5}) {
    SimulationSpec spec;
    GetParam().make_truth(spec.truth);
    spec.wind = reference::ramped_wind({W, 0}, 2.0, 1.0);
    spec.duration_s = 40;
    spec.theta_noise_rad = kNoise_rad;
    spec.seed = static_cast<std::uint32_t>(10 * W);
    const SimulatedRun run = estimate::simulate_history(spec);
    const double predicted_m_s =
        wind_a_base_model_infers_m_s(spec.params, reference::equilibrium_theta_rad(spec.truth, W));

    const estimate::EkfPass pass =
        estimate::run_ekf(spec.params, run.history, matched_ekf_options());
    const double t0 = spec.duration_s - 10;
    const double ekf = mean_after(estimate::ekf_wind(run.history, pass), t0);
    const double rts =
        mean_after(estimate::smoothed_wind(run.history, estimate::rts_smooth(pass)), t0);
    const double eq = mean_after(estimate::estimate_equilibrium(spec.params, run.history), t0);
    std::printf(
        "%s, W = %.2f: predicted %.4f (bias %+.2f %%); ekf %.4f, rts %.4f, equilibrium %.4f\n",
        GetParam().name, W, predicted_m_s, 100 * (predicted_m_s / W - 1), ekf, rts, eq);
    // The bias is real (≥ 0.5 %), and each estimator lands on the prediction
    // within a fifth of a percent — far closer than to the truth.
    EXPECT_GT(std::abs(predicted_m_s / W - 1), 0.005) << W;
    for (double est : {ekf, rts, eq}) EXPECT_NEAR(est, predicted_m_s, 0.002 * W) << W;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Truths, Mismatch,
    ::testing::Values(MismatchCase{"drag coefficient 2 % above what the estimator is told",
                                   [](reference::Physics& p) { p.drag_coefficient *= 1.02; }},
                      MismatchCase{"C_d on the standard sphere curve",
                                   [](reference::Physics& p) {
                                     p.drag_law.kind = reference::DragLaw::Kind::kSphereCurve;
                                     p.drag_law.scale = 1.0;
                                   }},
                      MismatchCase{"a 0.5 mm string dragged by the wind",
                                   [](reference::Physics& p) { p.string_diameter_m = 0.5e-3; }}),
    [](const auto& info) { return std::to_string(info.index); });

TEST(EstimatorsVsReference, WithTheTruthToldTheEstimatesAreUnbiased) {
  for (double W : {1.35, 4.35, 6.7}) {
    SimulationSpec spec;
    spec.wind = reference::ramped_wind({W, 0}, 2.0, 1.0);
    spec.duration_s = 40;
    spec.theta_noise_rad = kNoise_rad;
    spec.seed = static_cast<std::uint32_t>(100 * W);
    const SimulatedRun run = estimate::simulate_history(spec);
    const estimate::EkfPass pass =
        estimate::run_ekf(spec.params, run.history, matched_ekf_options());
    EXPECT_NEAR(mean_after(estimate::ekf_wind(run.history, pass), 30), W, 0.002 * W) << W;
    EXPECT_NEAR(mean_after(estimate::estimate_equilibrium(spec.params, run.history), 30), W,
                0.002 * W)
        << W;
  }
}

// The fit sees only c/m in a free swing (θ̈ = −g/L sin θ − c/(m L) |u| s): told a
// wrong mass it returns C_d scaled by m_told / m_true, and the wind estimated with
// that C_d and the same wrong mass is right again, because the equilibrium too
// depends on c/m only. Both steps on reference data.
TEST(EstimatorsVsReference, AWrongMassIsAbsorbedByTheFittedDragAndTheWindStaysRight) {
  reference::Physics truth;
  truth.drag_coefficient = 0.47;
  truth.mass_kg = 0.0028;
  model::ParamsD told = fit::testing::base_params_of(truth);
  told.ball_mass_kg = 0.0027;  // the user weighed 4 % light
  told.drag_coefficient = 0.40;

  fit::testing::SimulatedRun free;
  free.run_id = "free";
  free.theta0_rad = 84 * kDeg;
  free.duration_s = 40;
  free.noise_rad = kNoise_rad;
  fit::FitOptions fo;
  fo.base = told;
  const fit::FitResult f =
      fit::fit_trajectories({fit::testing::simulate_run_samples(truth, free)}, fo);
  const fit::Estimate* cd = f.find("cd");
  ASSERT_NE(cd, nullptr) << f.brief_report;
  const double cd_predicted = truth.drag_coefficient * told.ball_mass_kg / truth.mass_kg;
  std::printf("fitted C_d %.5f ± %.5f, predicted %.5f (truth %.3f)\n", cd->value, cd->sigma,
              cd_predicted, truth.drag_coefficient);
  EXPECT_NEAR(cd->value, cd_predicted, 0.004 * cd_predicted);

  told.drag_coefficient = cd->value;
  const double W = 4.35;
  SimulationSpec spec;
  spec.truth = truth;
  spec.params = told;
  spec.wind = reference::ramped_wind({W, 0}, 2.0, 1.0);
  spec.duration_s = 40;
  spec.theta_noise_rad = kNoise_rad;
  const SimulatedRun run = estimate::simulate_history(spec);
  const estimate::EkfPass pass = estimate::run_ekf(told, run.history, matched_ekf_options());
  const double ekf = mean_after(estimate::ekf_wind(run.history, pass), 30);
  std::printf("wind with the wrong mass and its fitted C_d: %.4f m/s (truth %.2f)\n", ekf, W);
  EXPECT_NEAR(ekf, W, 0.005 * W);
}

// Coverage over seeds: the fraction of runs whose final |W − truth| is within the
// filter's own 1σ (2σ) must be about 68 % (95 %). Runs of 20 s at two winds.
struct Coverage {
  int n = 0, within_1 = 0, within_2 = 0;
  double mean_nis = 0;
  double sq_error = 0, sq_sigma = 0;
  void add(double error, double sigma) {
    ++n;
    sq_error += error * error;
    sq_sigma += sigma * sigma;
    within_1 += std::abs(error) <= sigma;
    within_2 += std::abs(error) <= 2 * sigma;
  }
  double one() const { return static_cast<double>(within_1) / n; }
  double two() const { return static_cast<double>(within_2) / n; }
  std::string line() const {
    char b[160];
    std::snprintf(b, sizeof b, "1σ %.0f %%, 2σ %.0f %% (rms error %.2g, rms σ %.2g m/s)",
                  100 * one(), 100 * two(), std::sqrt(sq_error / n), std::sqrt(sq_sigma / n));
    return b;
  }
};

// Both estimators' coverage against the 68 % / 95 % of a consistent σ. 80 runs:
// the binomial 1σ of a 68 % share is 5 points, so ±12 is a 2.4σ band.
void expect_consistent(const char* what, const Coverage& ekf, const Coverage& rts, double nis) {
  std::printf("%s, %d runs: ekf %s; rts %s; mean NIS %.3f\n", what, ekf.n, ekf.line().c_str(),
              rts.line().c_str(), nis);
  for (const Coverage* c : {&ekf, &rts}) {
    EXPECT_NEAR(c->one(), 0.68, 0.12) << what;
    EXPECT_NEAR(c->two(), 0.95, 0.06) << what;
  }
}

TEST(EstimatorsVsReference, FilterAndSmootherSigmasCoverTheirErrorsInSteadyWind) {
  // The filter's model matches the truth: a wind steady from the start (no
  // ramp for a random walk to follow, so no walk), the true angle noise. The
  // filter starts 20 % off with a prior σ that covers it.
  Coverage ekf, rts;
  double nis_sum = 0;
  for (double W : {2.4, 5.5}) {
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
      SimulationSpec spec;
      spec.wind = reference::steady_wind({W, 0});
      spec.duration_s = 20;
      spec.theta_noise_rad = kNoise_rad;
      spec.seed = seed * 7919 + static_cast<std::uint32_t>(W * 10);
      const SimulatedRun run = estimate::simulate_history(spec);
      estimate::EkfOptions o = matched_ekf_options();
      o.wind_walk_m2_s3 = 0;  // the truth has none
      o.initial_wind_m_s = 0.8 * W;
      o.initial_wind_sigma_m_s = 0.5 * W;
      const estimate::EkfPass pass = estimate::run_ekf(spec.params, run.history, o);
      const WindSeries f = estimate::ekf_wind(run.history, pass);
      const WindSeries s = estimate::smoothed_wind(run.history, estimate::rts_smooth(pass));
      ekf.add(f.wind_m_s.back() - run.true_wind_m_s.back(), f.sigma_m_s.back());
      const std::size_t mid = s.size() / 4;
      rts.add(s.wind_m_s[mid] - run.true_wind_m_s[mid], s.sigma_m_s[mid]);
      nis_sum += estimate::mean_nis(pass);
    }
  }
  expect_consistent("steady wind", ekf, rts, nis_sum / ekf.n);
  EXPECT_NEAR(nis_sum / ekf.n, 1.0, 0.1);
}

TEST(EstimatorsVsReference, InGustsTheFilterSigmaCoversTheWindItTracks) {
  // Ornstein–Uhlenbeck gusts (3 % RMS, 0.3 s correlation) are not the filter's
  // random walk; told the walk whose short-term increments match them
  // (q = 2 σ_g² / τ), its σ must still cover the instantaneous wind.
  Coverage ekf, rts;
  double nis_sum = 0;
  const double intensity = 0.03, tau_s = 0.3;
  for (double W : {2.4, 5.5}) {
    for (std::uint32_t seed = 1; seed <= 40; ++seed) {
      SimulationSpec spec;
      spec.duration_s = 30;
      spec.wind =
          diagnose::testing::gusty_wind(W, 0, 2.0, 1.0, intensity, spec.duration_s + 1, seed);
      spec.theta_noise_rad = kNoise_rad;
      spec.seed = seed * 104729 + static_cast<std::uint32_t>(W * 10);
      spec.tolerances.absolute = spec.tolerances.relative = 1e-8;
      const SimulatedRun run = estimate::simulate_history(spec);
      estimate::EkfOptions o = matched_ekf_options();
      o.wind_walk_m2_s3 = 2 * std::pow(intensity * W, 2) / tau_s;
      const estimate::EkfPass pass = estimate::run_ekf(spec.params, run.history, o);
      const WindSeries f = estimate::ekf_wind(run.history, pass);
      const WindSeries s = estimate::smoothed_wind(run.history, estimate::rts_smooth(pass));
      const std::size_t mid = s.size() * 2 / 3;
      ekf.add(f.wind_m_s.back() - run.true_wind_m_s.back(), f.sigma_m_s.back());
      rts.add(s.wind_m_s[mid] - run.true_wind_m_s[mid], s.sigma_m_s[mid]);
      nis_sum += estimate::mean_nis(pass);
    }
  }
  expect_consistent("gusts", ekf, rts, nis_sum / ekf.n);
}

}  // namespace
}  // namespace windbob
