// The page's own C++ (web/bindings), built natively and checked against a
// second method: the Gauss–Newton dynamic estimator against the pipeline's
// Ceres one, the spherical RK4 against the Cartesian simulator, and the C_d fit
// against the reference simulator's known C_d.

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/estimate/dynamic_estimator.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/model/scenario.h"
#include "web/bindings/free_swing_cd_fit.h"
#include "web/bindings/spherical_rk4.h"
#include "web/bindings/window_dynamic.h"

namespace windbob::web {
namespace {

TEST(WindowDynamic, EqualsThePipelinesCeresSolveOnNoisySwing) {
  estimate::SimulationSpec spec;
  spec.params = estimate::base_params_of(spec.truth);
  spec.wind = reference::steady_wind({3.0, 0.0});
  spec.theta0_rad = 0.3;
  spec.duration_s = 8;
  spec.theta_noise_rad = 1e-3;
  spec.seed = 7;
  const estimate::SimulatedRun run = estimate::simulate_history(spec);
  estimate::DynamicOptions options;
  options.window_half_width = 2;
  const estimate::WindSeries ceres = estimate::estimate_dynamic(spec.params, run.history, options);
  const estimate::WindSeries gn = estimate_dynamic_gauss_newton(spec.params, run.history, 2);
  ASSERT_EQ(ceres.size(), gn.size());
  double worst = 0;
  int compared = 0;
  for (std::size_t k = 0; k < gn.size(); ++k) {
    ASSERT_EQ(std::isfinite(ceres.wind_m_s[k]), std::isfinite(gn.wind_m_s[k])) << "frame " << k;
    if (!std::isfinite(gn.wind_m_s[k])) continue;
    worst = std::max(worst, std::abs(ceres.wind_m_s[k] - gn.wind_m_s[k]));
    ++compared;
  }
  EXPECT_GT(compared, 200);
  EXPECT_LT(worst, 1e-8) << "largest difference from the Ceres solve, m/s";
}

TEST(SphericalRk4, AgreesWithTheCartesianSimulatorAwayFromThePole) {
  const model::Scenario sc = model::preset_scenario("conical_orbit");
  const auto cart = model::simulate(sc.params, sc.wind(), sc.initial_state(), sc.duration_s,
                                    1.0 / sc.sample_rate_hz, sc.max_step_s);
  const SphericalTrajectory sph =
      simulate_spherical(sc.params, sc.wind(), sc.theta0_rad, sc.phi0_rad, sc.theta_dot0_rad_s,
                         sc.phi_dot0_rad_s, sc.duration_s, 1.0 / sc.sample_rate_hz, sc.max_step_s);
  ASSERT_EQ(sph.theta_rad.size(), cart.size());
  EXPECT_LT(sph.first_non_finite_t_s, 0);
  double worst = 0;
  for (std::size_t k = 0; k < cart.size(); ++k)
    worst = std::max(worst, std::abs(sph.theta_rad[k] - cart[k].theta_rad));
  EXPECT_LT(worst, 1e-8);
}

TEST(SphericalRk4, BreaksDownAtThePole) {
  const model::Scenario sc = model::preset_scenario("fig7");  // starts at θ = 0
  const SphericalTrajectory sph =
      simulate_spherical(sc.params, sc.wind(), 0, 0, 0, 0, 1.0, 0.01, sc.max_step_s);
  EXPECT_DOUBLE_EQ(sph.first_non_finite_t_s, 0.01);
}

TEST(FreeSwingCdFit, FindsTheReferenceSimulatorsDragCoefficient) {
  estimate::SimulationSpec spec;
  spec.params = estimate::base_params_of(spec.truth);
  spec.theta0_rad = 0.6;
  spec.duration_s = 15;
  const estimate::SimulatedRun run = estimate::simulate_history(spec);
  model::ParamsD start = spec.params;
  start.drag_coefficient = 1.0;  // what the fit is told must not matter
  const CdFit fit = fit_free_swing_cd(start, run.history.t_s, run.history.theta_rad, 0.05, 2.0);
  EXPECT_NEAR(fit.drag_coefficient, spec.params.drag_coefficient, 1e-3);
  EXPECT_LT(fit.rms_rad, 1e-5);
}

TEST(FreeSwingCdFit, TooFewAnglesIsAnError) {
  const std::vector<double> t{0, 1, 2}, theta{0.1, NAN, 0.1};
  EXPECT_THROW(fit_free_swing_cd(model::ParamsD{}, t, theta, 0.05, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::web
