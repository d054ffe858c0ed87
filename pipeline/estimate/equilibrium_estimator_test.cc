// The equilibrium estimator against the model's equilibrium angle, and its σ
// against the spread actually produced by angle noise.

#include "pipeline/estimate/equilibrium_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "pipeline/estimate/simulated_history.h"
#include "pipeline/model/derived.h"

namespace windbob::estimate {
namespace {

AngleHistory constant_theta(double theta, int n, double fps) {
  AngleHistory h;
  for (int k = 0; k < n; ++k) {
    h.frame.push_back(k);
    h.t_s.push_back(k / fps);
    h.theta_rad.push_back(theta);
  }
  return h;
}

// tan θ = c W|W| / (m g), c = ½ ρ C_d π r²: the closed form, written here.
double closed_form_theta_rad(const model::ParamsD& P, double w) {
  const double r = P.ball_diameter_m / 2;
  const double c = 0.5 * P.air_density_kg_m3 * P.drag_coefficient * std::numbers::pi * r * r;
  return std::atan(c * w * std::abs(w) / (P.ball_mass_kg * P.gravity_m_s2));
}

TEST(EquilibriumEstimator, InvertsTheEquilibriumAngleAtEveryWind) {
  const model::ParamsD P;
  for (double w : {-3.0, 0.5, 1.35, 2.4, 4.35, 6.7}) {
    const AngleHistory h = constant_theta(closed_form_theta_rad(P, w), 10, 30);
    const WindSeries s = estimate_equilibrium(P, h);
    ASSERT_EQ(s.size(), 10u);
    for (std::size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(s.wind_m_s[k], w, 1e-12);
    EXPECT_EQ(s.method, "equilibrium");
  }
}

TEST(EquilibriumEstimator, WithExtraTermsInvertsTheReferenceEquilibrium) {
  // The same physics told to both: the model's extra terms, and the reference
  // simulator's own force balance for where the ball hangs (the oracle).
  model::ParamsD P;
  P.terms.of<model::AddedMass>() = 0.5;
  P.terms.buoyancy = true;
  P.terms.of<model::PivotStiffness>() = 3e-4;
  P.terms.of<model::WindShear>() = 0.8;
  P.terms.of<model::ReynoldsCd>() = -0.1;
  reference::Physics truth;
  truth.added_mass_coeff = 0.5;
  truth.buoyancy = true;
  truth.pivot_stiffness_n_m_rad = 3e-4;
  truth.wind_profile.kind = reference::WindProfile::Kind::kLinear;
  truth.wind_profile.shear_per_m = 0.8;
  truth.drag_law.kind = reference::DragLaw::Kind::kPowerLaw;
  truth.drag_law.exponent = -0.1;
  truth.drag_law.reference_re = model::kReynoldsRef;
  for (double w : {1.35, 4.35, 6.7}) {
    const double th = reference::equilibrium_theta_rad(truth, w);
    EXPECT_NEAR(wind_from_equilibrium(P, th), w, 1e-7) << w;
    EXPECT_GT(std::abs(model::wind_from_equilibrium_m_s(P, th) - w), 0.01)
        << w;  // base form is off
  }
}

TEST(EquilibriumEstimator, SettledSimulationGivesTheTrueWind) {
  SimulationSpec spec;
  spec.wind = reference::steady_wind({3.5, 0});
  spec.duration_s = 30;
  const SimulatedRun run = simulate_history(spec);
  const WindSeries s = estimate_equilibrium(spec.params, run.history);
  // The swing has decayed by e^{-σ t} with σ ≈ 0.3 /s: settled to ~1e-4.
  EXPECT_NEAR(s.wind_m_s.back(), 3.5, 1e-3);
  // While it swings, the estimate is biased: the method's known weakness.
  double worst = 0;
  for (std::size_t k = 0; k < 60; ++k) worst = std::max(worst, std::abs(s.wind_m_s[k] - 3.5));
  EXPECT_GT(worst, 1.0);
}

TEST(EquilibriumEstimator, SigmaMatchesTheScatterFromAngleNoise) {
  const model::ParamsD P;
  const double w = 4.0, noise = 3.5e-4;  // 0.02°
  AngleHistory h = constant_theta(closed_form_theta_rad(P, w), 3000, 30);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, noise);
  for (double& t : h.theta_rad) t += n(rng);
  EquilibriumOptions o;
  o.measurement_noise_rad = noise;
  const WindSeries s = estimate_equilibrium(P, h, o);
  double mean = 0, var = 0;
  for (double x : s.wind_m_s) mean += x / s.size();
  for (double x : s.wind_m_s) var += (x - mean) * (x - mean) / (s.size() - 1);
  EXPECT_NEAR(std::sqrt(var) / s.sigma_m_s[0], 1.0, 0.06);
  EXPECT_NEAR(mean, w, 3 * std::sqrt(var / s.size()) + 1e-4);
}

TEST(EquilibriumEstimator, FrameWithoutBallHasNoEstimateAndZeroAngleIsFinite) {
  const model::ParamsD P;
  AngleHistory h = constant_theta(0.0, 5, 30);
  h.theta_rad[2] = std::nan("");
  const WindSeries s = estimate_equilibrium(P, h);
  EXPECT_TRUE(std::isnan(s.wind_m_s[2]));
  EXPECT_EQ(s.wind_m_s[0], 0.0);
  EXPECT_TRUE(std::isfinite(s.sigma_m_s[0]));
  EXPECT_GT(s.sigma_m_s[0], 0.0);
}

}  // namespace
}  // namespace windbob::estimate
