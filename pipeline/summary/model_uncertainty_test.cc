// The wind's uncertainty from the fitted parameters, against closed forms of
// the base model's equilibrium W = sqrt(m g tan θ / (½ ρ C_d A)).

#include "pipeline/summary/model_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/model/derived.h"

namespace windbob::estimate {
namespace {

TEST(ModelUncertainty, DragCoefficientAloneGivesHalfItsRelativeError) {
  const model::ParamsD P;  // base model
  const double w = 4.35, sigma_cd = 0.01;
  // At fixed θ, W ∝ C_d^(-1/2): σ_W = W σ_Cd / (2 C_d).
  const double u =
      wind_sigma_from_fit(P, w, {"cd", "wind_m_s@t40"}, {{sigma_cd * sigma_cd, 0.0}, {0.0, 1.0}});
  EXPECT_NEAR(u, w * sigma_cd / (2 * P.drag_coefficient), 1e-6);
}

TEST(ModelUncertainty, WindPerAngleOfTheBaseModel) {
  // W = sqrt(m g tan θ / c): dW/dθ = W / (2 sin θ cos θ).
  const model::ParamsD P;
  const double w = 4.35;
  const double theta = model::equilibrium_theta_rad(P, w);
  EXPECT_NEAR(wind_per_angle(P, w), w / (2 * std::sin(theta) * std::cos(theta)), 1e-4 * w);
}

TEST(ModelUncertainty, CorrelationsAndIgnoredTermsCount) {
  model::ParamsD P;
  P.terms.of<model::WindShear>() = 0.5;
  const double w = 5.5;
  const double s_cd = 0.005, s_shear = 0.05, rho = -0.7;
  const double theta = model::equilibrium_theta_rad(P, w);
  // Slopes by a second, independent route: the estimator's own inversion
  // with each parameter moved by a full σ (linear enough at these sizes).
  auto wind_at = [&](double dcd, double ds) {
    model::ParamsD Q = P;
    Q.drag_coefficient += dcd;
    Q.terms.of<model::WindShear>() += ds;
    return wind_from_equilibrium(Q, theta);
  };
  const double j_cd = (wind_at(s_cd, 0) - wind_at(-s_cd, 0)) / (2 * s_cd);
  const double j_s = (wind_at(0, s_shear) - wind_at(0, -s_shear)) / (2 * s_shear);
  const double c = rho * s_cd * s_shear;
  const double expected =
      std::sqrt(j_cd * j_cd * s_cd * s_cd + j_s * j_s * s_shear * s_shear + 2 * j_cd * j_s * c);
  const std::vector<std::vector<double>> C = {{s_cd * s_cd, c, 0},
                                              {c, s_shear * s_shear, 0},
                                              {0, 0, 1e-4}};
  const double u = wind_sigma_from_fit(P, w, {"cd", "wind_shear_per_m", "time_scale"}, C);
  EXPECT_NEAR(u, expected, 1e-3 * expected);
  // s > 0: the raised ball feels w (1 + s h) > w, so less wind at rest holds it there.
  EXPECT_LT(j_s, 0.0);
  // The time scale leaves the equilibrium alone; the length of the base model does too.
  EXPECT_DOUBLE_EQ(wind_sigma_from_fit(model::ParamsD{}, w, {"time_scale", "length_m"},
                                       {{1e-4, 0}, {0, 1e-4}}),
                   0.0);
}

}  // namespace
}  // namespace windbob::estimate
