#include "pipeline/model/derived.h"

#include <gtest/gtest.h>

#include <cmath>

namespace windbob::model {
namespace {

TEST(Derived, NumericEquilibriumEqualsClosedFormForTheBaseModel) {
  const ParamsD P;
  for (double W : {-5.0, 0.0, 1.35, 4.35, 6.7, 12.0}) {
    EXPECT_NEAR(equilibrium_theta_rad(P, W), equilibrium_theta_base_rad(P, W), 1e-12) << W;
  }
}

TEST(Derived, EquilibriumEstimatorInvertsTheEquilibrium) {
  const ParamsD P;
  for (double W : {-3.0, 0.5, 1.35, 4.35, 6.7}) {
    EXPECT_NEAR(wind_from_equilibrium_m_s(P, equilibrium_theta_base_rad(P, W)), W, 1e-12);
  }
}

TEST(Derived, StiffnessAndBuoyancyMoveTheEquilibriumTheRightWay) {
  ParamsD P;
  const double base = equilibrium_theta_rad(P, 4.0);
  P.terms.of<model::PivotStiffness>() = 5e-4;  // a spring towards the vertical: less deflection
  EXPECT_LT(equilibrium_theta_rad(P, 4.0), base);
  P = ParamsD{};
  P.terms.buoyancy = true;  // lighter in air: more deflection
  EXPECT_GT(equilibrium_theta_rad(P, 4.0), base);
}

TEST(Derived, ReynoldsNumberOfTheStandardBall) {
  // docs/physics.md: Re ≈ 1.35e4 at 5 m/s for a 40 mm ball.
  EXPECT_NEAR(reynolds_number(ParamsD{}, 5.0), 1.225 * 5 * 0.04 / 1.81e-5, 1e-9);
  EXPECT_NEAR(reynolds_number(ParamsD{}, 5.0) / 1.35e4, 1.0, 0.01);
}

TEST(Derived, SphereDragCorrelationFollowsTheStandardCurve) {
  // Stokes drag at low Re, the Newton plateau ≈ 0.4 at 1e3–1e5, drag crisis past 3e5.
  EXPECT_NEAR(sphere_cd_correlation(0.1) / (24 / 0.1), 1.0, 0.05);
  for (double re : {2e3, 1.35e4, 5e4}) {
    EXPECT_GT(sphere_cd_correlation(re), 0.35) << re;
    EXPECT_LT(sphere_cd_correlation(re), 0.50) << re;
  }
  EXPECT_LT(sphere_cd_correlation(5e5), 0.25);
}

}  // namespace
}  // namespace windbob::model
