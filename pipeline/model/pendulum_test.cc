// The three forms of the equations of motion agree with each other, and
// automatic differentiation passes through them without NaN.

#include "pipeline/model/pendulum.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/model/simulator.h"

namespace windbob::model {
namespace {

ParamsD params_with_all_terms() {
  ParamsD P;
  P.terms.of<model::AddedMass>() = 0.5;
  P.terms.buoyancy = true;
  P.terms.of<model::LinearDamping>() = 2e-4;
  P.terms.of<model::CoulombFriction>() = 2e-6;
  P.terms.of<model::PivotStiffness>() = 3e-4;
  P.terms.of<model::ReynoldsCd>() = -0.1;
  P.terms.of<model::WindShear>() = 0.8;
  P.terms.of<model::WakeAsymmetry>() = 0.1;
  return P;
}

// p̈ from the spherical form, mapped back to Cartesian coordinates.
Eigen::Vector3d spherical_as_cartesian(const ParamsD& P, double th, double ph, double thd,
                                       double phd, const Eigen::Vector2d& w) {
  double thdd = 0, phdd = 0;
  spherical_acceleration<double>(P, th, ph, thd, phd, w, &thdd, &phdd);
  // p = L n(θ, φ); differentiate twice numerically-free via the chain rule.
  const double L = P.length_m, st = std::sin(th), ct = std::cos(th), sp = std::sin(ph),
               cp = std::cos(ph);
  const Eigen::Vector3d n_th(ct * cp, ct * sp, st);      // ∂n/∂θ
  const Eigen::Vector3d n_ph(-st * sp, st * cp, 0);      // ∂n/∂φ
  const Eigen::Vector3d n_thth(-st * cp, -st * sp, ct);  // ∂²n/∂θ²
  const Eigen::Vector3d n_thph(-ct * sp, ct * cp, 0);    // ∂²n/∂θ∂φ
  const Eigen::Vector3d n_phph(-st * cp, -st * sp, 0);   // ∂²n/∂φ²
  return L * (n_th * thdd + n_ph * phdd + n_thth * thd * thd + 2 * n_thph * thd * phd +
              n_phph * phd * phd);
}

TEST(Pendulum, SphericalAndCartesianFormsAgreeAwayFromTheBottom) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> th(0.2, 1.3), ph(-3.0, 3.0), rate(-3.0, 3.0),
      wind(-6.0, 6.0);
  for (const ParamsD& P : {ParamsD{}, params_with_all_terms()}) {
    for (int i = 0; i < 200; ++i) {
      const double t = th(rng), p = ph(rng), td = rate(rng), pd = rate(rng);
      const Eigen::Vector2d w(wind(rng), wind(rng));
      const CartesianState s = state_from_spherical(P.length_m, t, p, td, pd);
      const Eigen::Vector3d a_cart = cartesian_acceleration<double>(P, s.p_m, s.v_m_s, w);
      const Eigen::Vector3d a_sph = spherical_as_cartesian(P, t, p, td, pd, w);
      EXPECT_LT((a_cart - a_sph).norm(), 1e-9 * (1 + a_cart.norm())) << "sample " << i;
    }
  }
}

TEST(Pendulum, PlanarEqualsCartesianInThePlane) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> th(-1.4, 1.4), rate(-6.0, 6.0), wind(-7.0, 7.0);
  for (const ParamsD& P : {ParamsD{}, params_with_all_terms()}) {
    for (int i = 0; i < 500; ++i) {
      const double t = th(rng), td = rate(rng), W = wind(rng);
      const CartesianState s = state_from_spherical(P.length_m, t, 0.0, td, 0.0);
      const Eigen::Vector3d a = cartesian_acceleration<double>(P, s.p_m, s.v_m_s, {W, 0.0});
      // In the plane, θ̈ = a · e_θ / L (the radial part is the centripetal term).
      const Eigen::Vector3d e_theta(std::cos(t), 0, std::sin(t));
      EXPECT_NEAR(a.y(), 0.0, 1e-12);
      EXPECT_NEAR(a.dot(e_theta) / P.length_m, planar_theta_ddot<double>(P, t, td, W),
                  1e-9 * (1 + std::abs(a.norm())))
          << "θ=" << t << " θ̇=" << td << " W=" << W;
    }
  }
}

TEST(Pendulum, CartesianFormIsFiniteAtTheBottomWhereSphericalIsNot) {
  const ParamsD P;
  const Eigen::Vector3d p(0, 0, -P.length_m), v(1.5, 0.3, 0);
  const Eigen::Vector3d a = cartesian_acceleration<double>(P, p, v, {2.0, 0.0});
  EXPECT_TRUE(a.allFinite());
  double thdd = 0, phdd = 0;
  spherical_acceleration<double>(P, 0.0, 0.0, 1.0, 0.5, {2.0, 0.0}, &thdd, &phdd);
  EXPECT_FALSE(std::isfinite(phdd));  // 1/sin θ: the singularity of the spherical form
}

TEST(Pendulum, AutodiffIsFiniteStartingFromRestInStillAir) {
  using J = ceres::Jet<double, 3>;
  const Params<J> P = params_with_all_terms().cast<J>();
  const J theta(0.0, 0), theta_dot(0.0, 1), W(0.0, 2);
  const J acc = planar_theta_ddot<J>(P, theta, theta_dot, W);
  EXPECT_TRUE(std::isfinite(acc.a));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(acc.v[k])) << k;
  // ∂θ̈/∂θ at the bottom in still air: −(m_g g + k/L)/(m_i L) (buoyancy, stiffness).
  const ParamsD Pd = params_with_all_terms();
  const double expected = -(Pd.gravitational_mass_kg() * Pd.gravity_m_s2 +
                            Pd.terms.of<model::PivotStiffness>() / Pd.length_m) /
                          (Pd.inertial_mass_kg() * Pd.length_m);
  EXPECT_NEAR(acc.v[0], expected, 1e-9 * std::abs(expected));
}

TEST(Pendulum, TensionOfABallHangingAtRestIsItsWeight) {
  const ParamsD P;
  const double T = string_tension_n<double>(P, {0, 0, -P.length_m}, {0, 0, 0}, {0, 0});
  EXPECT_NEAR(T, P.ball_mass_kg * P.gravity_m_s2, 1e-15);
  // Moving through the bottom at speed v it adds m v² / L.
  const double T2 = string_tension_n<double>(P, {0, 0, -P.length_m}, {0, 2.0, 0}, {0, 0});
  const double drag_free = P.ball_mass_kg * (P.gravity_m_s2 + 4.0 / P.length_m);
  EXPECT_NEAR(T2, drag_free, 1e-12);
}

}  // namespace
}  // namespace windbob::model
