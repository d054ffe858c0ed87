// The partials of the planar equation against a second method, Richardson-
// extrapolated central differences of model::planar_theta_ddot, with and without
// every effect; and the EKF's propagation against its own linearisation.

#include "pipeline/estimate/planar_partials.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "pipeline/estimate/ekf.h"
#include "pipeline/model/pendulum.h"

namespace windbob::estimate {
namespace {

model::ParamsD all_terms() {
  model::ParamsD P;
  P.terms.of<model::AddedMass>() = 0.5;
  P.terms.buoyancy = true;
  P.terms.of<model::LinearDamping>() = 2e-4;
  P.terms.of<model::CoulombFriction>() = 2e-6;
  P.terms.of<model::PivotStiffness>() = 3e-4;
  P.terms.of<model::ReynoldsCd>() = -0.1;
  P.terms.of<model::WindShear>() = 0.8;
  P.terms.of<model::WakeAsymmetry>() = 0.1;
  P.terms.of<model::JetProfile>() = 1 / (2 * 0.15 * 0.15);
  return P;
}

using Jet = ceres::Jet<double, 3>;

Jet autodiff(const model::ParamsD& P, double th, double om, double w) {
  const model::Params<Jet> PJ = P.cast<Jet>();
  return model::planar_theta_ddot<Jet>(PJ, Jet(th, 0), Jet(om, 1), Jet(w, 2));
}

// ∂θ̈/∂x_k by central differences at steps h and h/2, Richardson-combined
// (error O(h⁴)).
double numeric_partial(const model::ParamsD& P, std::array<double, 3> x, int k, double h) {
  auto f = [&](double d) {
    std::array<double, 3> y = x;
    y[k] += d;
    return model::planar_theta_ddot<double>(P, y[0], y[1], y[2]);
  };
  const double d1 = (f(h) - f(-h)) / (2 * h), d2 = (f(h / 2) - f(-h / 2)) / h;
  return (4 * d2 - d1) / 3;
}

TEST(PlanarPartials, MatchFiniteDifferencesOfTheModelEverywhere) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> th(-1.3, 1.3), om(-4.0, 4.0), wind(-8.0, 8.0);
  for (const model::ParamsD& P : {model::ParamsD{}, all_terms()}) {
    for (int i = 0; i < 2000; ++i) {
      const double t = th(rng), o = om(rng), w = wind(rng);
      const PlanarPartials a = planar_partials(P, t, o, w);
      const double value = model::planar_theta_ddot<double>(P, t, o, w);
      EXPECT_NEAR(a.theta_ddot_rad_s2, value, 1e-12 * (1 + std::abs(value))) << i;
      const double d[3] = {a.d_theta, a.d_theta_dot, a.d_wind};
      for (int k = 0; k < 3; ++k) {
        const double n = numeric_partial(P, {t, o, w}, k, 1e-4);
        EXPECT_NEAR(d[k], n, 1e-6 * (1 + std::abs(n))) << i << " partial " << k;
      }
    }
  }
}

TEST(PlanarPartials, EkfJacobianIsTheAutodiffJacobianOfItsDynamics) {
  const model::ParamsD P = all_terms();
  const Vector3 x(0.3, -0.7, 4.2);
  const Jet j = autodiff(P, x(0), x(1), x(2));
  Matrix3 expected = Matrix3::Zero();
  expected(0, 1) = 1;
  expected.row(1) = j.v.transpose();
  EXPECT_LT((ekf_jacobian(P, x) - expected).norm(), 1e-10);
  EXPECT_NEAR(ekf_dynamics(P, x)(1), j.a, 1e-12);
  EXPECT_EQ(ekf_dynamics(P, x)(2), 0.0);
}

TEST(EkfPropagation, TransitionMatrixMatchesFiniteDifferencesOfTheMean) {
  const model::ParamsD P;
  const Vector3 x(0.2, 0.5, 3.0);
  const double dt = 1.0 / 30;
  const Matrix3 zero = Matrix3::Zero();
  const Propagated base = ekf_propagate(P, x, Matrix3::Identity(), zero, dt, 1.0 / 240);
  for (int i = 0; i < 3; ++i) {
    const double h = 1e-6;
    Vector3 dx = Vector3::Zero();
    dx(i) = h;
    const Vector3 plus = ekf_propagate(P, x + dx, zero, zero, dt, 1.0 / 240).x;
    const Vector3 minus = ekf_propagate(P, x - dx, zero, zero, dt, 1.0 / 240).x;
    const Vector3 column = (plus - minus) / (2 * h);
    EXPECT_LT((column - base.phi.col(i)).norm(), 1e-6 * (1 + column.norm())) << i;
  }
  // Without process noise the covariance is carried by the transition alone.
  const Matrix3 P0 = Vector3(1e-4, 4e-2, 1.0).asDiagonal();
  const Propagated p = ekf_propagate(P, x, P0, zero, dt, 1.0 / 240);
  const Matrix3 expected = p.phi * P0 * p.phi.transpose();
  EXPECT_LT((p.P - expected).norm(), 1e-6 * expected.norm());
}

}  // namespace
}  // namespace windbob::estimate
