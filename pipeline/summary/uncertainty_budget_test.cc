// The uncertainty budget against sensitivities worked out by hand from the
// balance of torques about the pivot at rest in a steady wind W:
//   c W² L cos θ = m g L sin θ + k θ    (c = ½ ρ C_d A, k a pivot stiffness)
// so W² = m g tan θ / c + k θ / (c L cos θ).

#include "pipeline/summary/uncertainty_budget.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/model/derived.h"

namespace windbob::estimate {
namespace {

const BudgetLine& line(const UncertaintyBudget& b, const std::string& source) {
  for (const BudgetLine& l : b.lines)
    if (l.source == source) return l;
  throw std::runtime_error("no budget line " + source);
}

BudgetInputs inputs(double W) {
  BudgetInputs in;
  in.wind_m_s = W;
  in.u_scatter_m_s = 0.03;
  in.cd_sigma = 0.004;
  in.u_fitted_m_s = 0.01;  // below C_d's own part: nothing beyond it
  in.theta_tracking_rad = 2e-4;
  in.pivot_sigma_px = 1.5;
  in.pivot_to_rest_px = 780;
  in.string_length_sigma_m = 0.002;
  in.fps_sigma = 0.01;
  return in;
}

// The base model: tan θ = c W² / (m g), no L in it.
TEST(UncertaintyBudget, BaseModelAgainstTheClosedForm) {
  const model::ParamsD P;  // the standard ball, L = 0.60 m, C_d = 0.45
  const double W = 4.35;
  const UncertaintyBudget b = uncertainty_budget(P, inputs(W));
  const double c = P.drag_constant_kg_m(), mg = P.ball_mass_kg * P.gravity_m_s2;
  const double theta = std::atan(c * W * W / mg);
  // W = √(m g tan θ / c): dW/dθ = √(m g / c) sec²θ / (2 √tan θ).
  const double dw_dtheta =
      std::sqrt(mg / c) / (std::cos(theta) * std::cos(theta)) / (2 * std::sqrt(std::tan(theta)));
  EXPECT_NEAR(line(b, "tracking").sensitivity, dw_dtheta, 1e-4 * dw_dtheta);
  EXPECT_NEAR(line(b, "tracking").u_m_s, dw_dtheta * 2e-4, 1e-4 * dw_dtheta * 2e-4);
  // Pivot: δθ = δ · 2 sin(θ/2) / ℓ.
  const double pivot = dw_dtheta * 2 * std::sin(theta / 2) / 780 * 1.5;
  EXPECT_NEAR(line(b, "pivot").u_m_s, pivot, 1e-4 * pivot);
  // W ∝ C_d^(−1/2) at a fixed angle: |∂W/∂C_d| = W / (2 C_d).
  EXPECT_NEAR(line(b, "drag_coefficient").sensitivity, W / (2 * 0.45), 1e-4 * W);
  EXPECT_DOUBLE_EQ(line(b, "fitted_other").u_m_s, 0.0);
  // L cancels from the torques: the string length does not move W, nor does time.
  EXPECT_NEAR(line(b, "string_length").sensitivity, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(line(b, "frame_rate").u_m_s, 0.0);
  EXPECT_DOUBLE_EQ(line(b, "turbulence").u_m_s, 0.03);
  double u2 = 0;
  for (const BudgetLine& l : b.lines) u2 += l.u_m_s * l.u_m_s;
  EXPECT_NEAR(b.combined_m_s, std::sqrt(u2), 1e-15);
  EXPECT_GT(b.combined_m_s, 0.03);
}

// With a pivot stiffness the length enters: 2 W ∂W/∂L = −k θ / (c L² cos θ).
TEST(UncertaintyBudget, StringLengthPartIsTheHandSensitivity) {
  model::ParamsD P;
  P.terms.of<model::PivotStiffness>() = 3e-4;
  for (double W : {1.35, 4.35}) {
    const double theta = model::equilibrium_theta_rad(P, W);
    const double c = P.drag_constant_kg_m(), L = P.length_m;
    // The model's equilibrium is the torque balance above (a check of the oracle's premise).
    const double w_balance = std::sqrt(P.ball_mass_kg * P.gravity_m_s2 * std::tan(theta) / c +
                                       3e-4 * theta / (c * L * std::cos(theta)));
    ASSERT_NEAR(w_balance, W, 1e-6 * W);
    const double dw_dl = 3e-4 * theta / (2 * W * c * L * L * std::cos(theta));
    const UncertaintyBudget b = uncertainty_budget(P, inputs(W));
    EXPECT_NEAR(line(b, "string_length").sensitivity, dw_dl, 1e-4 * dw_dl) << W;
    EXPECT_NEAR(line(b, "string_length").u_m_s, dw_dl * 0.002, 1e-4 * dw_dl * 0.002) << W;
    // A fit that carries L already leaves the manifest's part out.
    BudgetInputs fitted = inputs(W);
    fitted.length_fitted = true;
    EXPECT_DOUBLE_EQ(line(uncertainty_budget(P, fitted), "string_length").u_m_s, 0.0);
  }
}

// What the fit holds beyond C_d is its remainder in quadrature.
TEST(UncertaintyBudget, FittedRemainderBeyondTheDragCoefficient) {
  const model::ParamsD P;
  BudgetInputs in = inputs(2.3);
  const double u_cd = line(uncertainty_budget(P, in), "drag_coefficient").u_m_s;
  in.u_fitted_m_s = 2 * u_cd;
  EXPECT_NEAR(line(uncertainty_budget(P, in), "fitted_other").u_m_s, std::sqrt(3.0) * u_cd, 1e-12);
}

}  // namespace
}  // namespace windbob::estimate
