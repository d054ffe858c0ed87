// The reference simulator against oracles that owe nothing to it: closed-form
// periods, conservation of energy, force balances solved here by plain bisection,
// the published drag curve, and the exact decay laws of damped oscillators.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "datasets/reference/reference_pendulum.h"

namespace windbob::reference {
namespace {

constexpr double kPi = std::numbers::pi;

Physics no_air() {
  Physics P;
  P.drag_coefficient = 0;
  return P;
}

double ball_area_m2(const Physics& P) { return kPi * P.diameter_m * P.diameter_m / 4; }
double ball_volume_m3(const Physics& P) {
  return kPi * P.diameter_m * P.diameter_m * P.diameter_m / 6;
}

// Times at which x crosses zero upwards; one Newton step from the nearest sample
// (x is odd about a crossing, so the error is third order in the sample step).
std::vector<double> upward_crossings(const std::vector<Sample>& s) {
  std::vector<double> t;
  for (size_t k = 1; k < s.size(); ++k) {
    if (s[k - 1].p_m.x() < 0 && s[k].p_m.x() >= 0) {
      const Sample& n = std::abs(s[k - 1].p_m.x()) < std::abs(s[k].p_m.x()) ? s[k - 1] : s[k];
      t.push_back(n.t_s - n.p_m.x() / n.v_m_s.x());
    }
  }
  return t;
}

double measured_period_s(const std::vector<Sample>& s) {
  const std::vector<double> t = upward_crossings(s);
  EXPECT_GE(t.size(), 3u);
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

// Plain bisection on [a, b] (f changes sign): the tests' own root finder.
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

TEST(ReferencePendulum, SmallAnglePeriodIsTwoPiSqrtLOverG) {
  const Physics P = no_air();
  const double theta0 = 0.005;
  const auto s =
      simulate(P, steady_wind({0, 0}), state_from_angles(P.length_m, theta0, 0, 0, 0), 16, 1e-3);
  const double T = measured_period_s(s);
  EXPECT_NEAR(T / (2 * kPi * std::sqrt(P.length_m / P.gravity_m_s2)), 1.0, 1e-5);
}

TEST(ReferencePendulum, LargeAmplitudePeriodIsTheEllipticIntegral) {
  const Physics P = no_air();
  for (const double deg : {30.0, 84.0}) {
    const double theta0 = deg * kPi / 180;
    const auto s =
        simulate(P, steady_wind({0, 0}), state_from_angles(P.length_m, theta0, 0, 0, 0), 20, 1e-3);
    const double exact =
        4 * std::sqrt(P.length_m / P.gravity_m_s2) * std::comp_ellint_1(std::sin(theta0 / 2));
    EXPECT_NEAR(measured_period_s(s) / exact, 1.0, 1e-8) << deg << " deg";
  }
}

TEST(ReferencePendulum, EnergyIsConservedAndTheBobStaysOnTheSphereWithoutAir) {
  const Physics P = no_air();
  // An out-of-plane start too, so both coordinates and the mass matrix's
  // coupling are exercised.
  const auto s = simulate(P, steady_wind({0, 0}),
                          state_from_angles(P.length_m, 84 * kPi / 180, 0.3, 0, 1.5), 30, 0.01);
  const auto energy = [&](const Sample& x) {
    return 0.5 * P.mass_kg * x.v_m_s.squaredNorm() + P.mass_kg * P.gravity_m_s2 * x.p_m.z();
  };
  const double scale = P.mass_kg * P.gravity_m_s2 * P.length_m;
  double worst_energy = 0, worst_length = 0;
  for (const Sample& x : s) {
    worst_energy = std::max(worst_energy, std::abs(energy(x) - energy(s.front())) / scale);
    worst_length = std::max(worst_length, std::abs(x.p_m.norm() - P.length_m));
  }
  EXPECT_LT(worst_energy, 1e-9);
  EXPECT_LT(worst_length, 1e-9);
}

TEST(ReferencePendulum, EquilibriumAngleBalancesConstantDragAndGravity) {
  Physics P;
  for (const double W : {1.5, 4.0, 6.5}) {
    const double expected = std::atan(0.5 * P.air_density_kg_m3 * P.drag_coefficient *
                                      ball_area_m2(P) * W * W / (P.mass_kg * P.gravity_m_s2));
    EXPECT_NEAR(equilibrium_theta_rad(P, W), expected, 1e-12) << W;
  }
  // The simulated ball, blown from rest, settles there.
  const double W = 4.0;
  const auto s = simulate(P, ramped_wind({W, 0}, 0.5, 1.0),
                          state_from_angles(P.length_m, 0, 0, 0, 0), 40, 0.05);
  const double theta_end = std::atan2(s.back().p_m.head<2>().norm(), -s.back().p_m.z());
  EXPECT_NEAR(theta_end, equilibrium_theta_rad(P, W), 1e-6);
  EXPECT_NEAR(s.back().p_m.y(), 0, 1e-12);
}

TEST(ReferencePendulum, CliftGauvinDragCurve) {
  const auto formula = [](double re) {
    return 24 / re * (1 + 0.15 * std::pow(re, 0.687)) + 0.42 / (1 + 42500 * std::pow(re, -1.16));
  };
  for (const double re : {0.1, 1.0, 10.0, 100.0, 1e3, 1e4, 1.35e4, 1e5}) {
    EXPECT_NEAR(sphere_drag_curve(re), formula(re), 1e-12 * formula(re)) << re;
  }
  // Against the physical curve: Stokes' 24/Re at creeping flow, ≈ 0.47 at 1e3,
  // the Newton plateau ≈ 0.4–0.45 at 1e4..1e5.
  EXPECT_NEAR(sphere_drag_curve(0.01) * 0.01 / 24, 1.0, 0.02);
  EXPECT_NEAR(sphere_drag_curve(1e3), 0.47, 0.01);
  EXPECT_GT(sphere_drag_curve(1e4), 0.40);
  EXPECT_LT(sphere_drag_curve(1e4), 0.42);
  EXPECT_GT(sphere_drag_curve(1e5), 0.40);
  EXPECT_LT(sphere_drag_curve(1e5), 0.50);

  Physics P;
  P.drag_law.kind = DragLaw::Kind::kSphereCurve;
  P.drag_law.scale = 1.2;
  EXPECT_NEAR(drag_coefficient_at(P, 1e4), 1.2 * formula(1e4), 1e-12);
  P.drag_law = {};
  P.drag_law.kind = DragLaw::Kind::kPowerLaw;
  P.drag_law.exponent = 0.1;
  // reference_re = 0: Re of the ball at 5 m/s.
  const double re5 = P.air_density_kg_m3 * 5 * P.diameter_m / P.air_viscosity_pa_s;
  EXPECT_NEAR(reynolds_number(P, 5), re5, 1e-9);
  EXPECT_NEAR(drag_coefficient_at(P, re5), P.drag_coefficient, 1e-15);
  EXPECT_NEAR(drag_coefficient_at(P, 2 * re5), P.drag_coefficient * std::pow(2.0, 0.1), 1e-15);
}

// Force balance at rest in the x–z plane with the profile's factor at the
// ball's height L (1 − cos θ): c W² f² cos θ = m g sin θ.
double profile_equilibrium(const Physics& P, double W,
                           const std::function<double(double)>& factor) {
  const double c = 0.5 * P.air_density_kg_m3 * P.drag_coefficient * ball_area_m2(P);
  return bisect(
      [&](double th) {
        const double f = factor(P.length_m * (1 - std::cos(th)));
        return c * W * W * f * f * std::cos(th) - P.mass_kg * P.gravity_m_s2 * std::sin(th);
      },
      0, kPi / 2);
}

TEST(ReferencePendulum, JetProfileLowersAndShearRaisesTheEquilibrium) {
  const double W = 5.0;
  Physics uniform;
  Physics jet;
  jet.wind_profile.kind = WindProfile::Kind::kGaussian;
  jet.wind_profile.half_width_m = 0.15;
  Physics sheared;
  sheared.wind_profile.kind = WindProfile::Kind::kLinear;
  sheared.wind_profile.shear_per_m = 0.5;
  const double th_uniform = equilibrium_theta_rad(uniform, W);
  const double th_jet = equilibrium_theta_rad(jet, W);
  const double th_shear = equilibrium_theta_rad(sheared, W);
  EXPECT_NEAR(th_jet,
              profile_equilibrium(jet, W,
                                  [](double h) { return std::exp(-h * h / (2 * 0.15 * 0.15)); }),
              1e-10);
  EXPECT_NEAR(th_shear, profile_equilibrium(sheared, W, [](double h) { return 1 + 0.5 * h; }),
              1e-10);
  EXPECT_LT(th_jet, th_uniform - 0.01);
  EXPECT_GT(th_shear, th_uniform + 0.005);

  // The simulated ball settles at the jet's equilibrium too.
  const auto s = simulate(jet, ramped_wind({W, 0}, 0.5, 1.0),
                          state_from_angles(jet.length_m, 0, 0, 0, 0), 40, 0.05);
  EXPECT_NEAR(std::atan2(s.back().p_m.x(), -s.back().p_m.z()), th_jet, 1e-6);
}

TEST(ReferencePendulum, StringDragAddsHalfItsMomentArm) {
  Physics P;
  P.string_diameter_m = 0.5e-3;
  const double W = 5.0;
  const double c_ball = 0.5 * P.air_density_kg_m3 * P.drag_coefficient * ball_area_m2(P);
  const double c_string =
      0.5 * P.air_density_kg_m3 * P.string_drag_coefficient * P.string_diameter_m;
  // At rest the string sees W cos θ across it along its whole length; its
  // moment L² ∫ s ds = L²/2 acts like a force L/2 · c_s W² cos² θ at the bob.
  const double expected = bisect(
      [&](double th) {
        const double ct = std::cos(th);
        return c_ball * W * W * ct + 0.5 * P.length_m * c_string * W * W * ct * ct -
               P.mass_kg * P.gravity_m_s2 * std::sin(th);
      },
      0, kPi / 2);
  EXPECT_NEAR(equilibrium_theta_rad(P, W), expected, 1e-10);
  Physics bare = P;
  bare.string_diameter_m = 0;
  EXPECT_GT(equilibrium_theta_rad(P, W), equilibrium_theta_rad(bare, W) + 0.005);
}

TEST(ReferencePendulum, PivotStiffnessRaisesTheSmallAngleFrequency) {
  Physics P = no_air();
  P.pivot_stiffness_n_m_rad = 3e-4;
  const double L = P.length_m;
  const double omega2 = P.gravity_m_s2 / L + P.pivot_stiffness_n_m_rad / (P.mass_kg * L * L);
  const auto s = simulate(P, steady_wind({0, 0}), state_from_angles(L, 0.003, 0, 0, 0), 16, 1e-3);
  EXPECT_NEAR(measured_period_s(s) * std::sqrt(omega2) / (2 * kPi), 1.0, 2e-6);
  // The shift is ~1 %, far beyond the tolerance.
  EXPECT_GT(2 * kPi / measured_period_s(s), 1.004 * std::sqrt(P.gravity_m_s2 / L));
}

TEST(ReferencePendulum, LinearDampingDecaysTheAmplitudeExponentially) {
  Physics P = no_air();
  P.linear_damping_kg_s = 5e-4;
  const double L = P.length_m;
  const double gamma = P.linear_damping_kg_s / (2 * P.mass_kg);
  const double omega_d = std::sqrt(P.gravity_m_s2 / L - gamma * gamma);
  const auto s = simulate(P, steady_wind({0, 0}), state_from_angles(L, 0.002, 0, 0, 0), 20, 0.01);
  // Envelope of x = A e^{−γt} cos(ω_d t + φ): A e^{−γt} = |(x, (ẋ + γx)/ω_d)|.
  const auto envelope = [&](const Sample& x) {
    return std::hypot(x.p_m.x(), (x.v_m_s.x() + gamma * x.p_m.x()) / omega_d);
  };
  for (const size_t k : {size_t{500}, size_t{1000}, size_t{2000}}) {
    EXPECT_NEAR(envelope(s[k]) / envelope(s[0]), std::exp(-gamma * s[k].t_s), 1e-5) << s[k].t_s;
  }
}

TEST(ReferencePendulum, CoulombFrictionTakesEnergyTauPerRadian) {
  // Between turning points θ1 → θ2 (on opposite sides) friction does work
  // τ (θ1 + θ2): m g L (cos θ2 − cos θ1) = τ (θ1 + θ2), exactly, at any amplitude.
  Physics P = no_air();
  P.pivot_friction_torque_n_m = 3e-5;
  const double L = P.length_m, mgL = P.mass_kg * P.gravity_m_s2 * L;
  const auto s = simulate(P, steady_wind({0, 0}), state_from_angles(L, 0.5, 0, 0, 0), 8, 1e-3);
  std::vector<double> turning;  // |θ| at the turning points
  for (size_t k = 1; k < s.size(); ++k) {
    if ((s[k - 1].v_m_s.x() > 0) != (s[k].v_m_s.x() > 0)) {
      const Sample& n = s[k];
      // One Newton step on ẋ; the peak value of x then follows to second order.
      const double dt = -n.v_m_s.x() / n.a_m_s2.x();
      turning.push_back(
          std::asin(std::abs(n.p_m.x() + n.v_m_s.x() * dt + 0.5 * n.a_m_s2.x() * dt * dt) / L));
    }
  }
  ASSERT_GE(turning.size(), 8u);
  for (size_t i = 1; i < turning.size(); ++i) {
    const double tau =
        mgL * (std::cos(turning[i]) - std::cos(turning[i - 1])) / (turning[i] + turning[i - 1]);
    EXPECT_NEAR(tau / P.pivot_friction_torque_n_m, 1.0, 2e-3) << i;
  }
}

TEST(ReferencePendulum, FroudeKrylovForceTiltsTheBallInAnAcceleratingFlow) {
  // No drag, the air accelerating steadily at a: the ball hangs where
  // (1 + C_a) ρ V a balances its weight less buoyancy.
  Physics P = no_air();
  P.added_mass_coeff = 0.5;
  P.buoyancy = true;
  P.linear_damping_kg_s = 5e-3;  // to let it settle
  const double a = 5.0;
  const WindFn wind = [a](double t) { return Eigen::Vector2d(a * t, 0); };
  const double rho_v = P.air_density_kg_m3 * ball_volume_m3(P);
  const double expected =
      std::atan((1 + P.added_mass_coeff) * rho_v * a / ((P.mass_kg - rho_v) * P.gravity_m_s2));
  const auto s = simulate(P, wind, state_from_angles(P.length_m, 0, 0, 0, 0), 30, 0.1);
  EXPECT_NEAR(std::atan2(s.back().p_m.x(), -s.back().p_m.z()), expected, 1e-9);
  EXPECT_GT(expected, 0.01);
}

TEST(ReferencePendulum, WakeCutsTheWindOnlyWhenMovingDownwind) {
  Physics wake;
  wake.wake_deficit = 0.1;
  const double W = 4.0;
  const State fast_down = state_from_angles(wake.length_m, 0.3, 0, 2.0, 0);  // ẋ = 1.15 m/s
  const State fast_up = state_from_angles(wake.length_m, 0.3, 0, -2.0, 0);
  const auto accel = [](const Physics& P, double wind, const State& s) {
    return Simulator(P, steady_wind({wind, 0}), s).sample().a_m_s2;
  };
  const Physics plain;
  // Well past wake_speed_m_s: the ball feels (1 − deficit) of the wind.
  EXPECT_LT((accel(wake, W, fast_down) - accel(plain, W * 0.9, fast_down)).norm(), 1e-12);
  EXPECT_LT((accel(wake, W, fast_up) - accel(plain, W, fast_up)).norm(), 1e-12);
  EXPECT_GT((accel(wake, W, fast_down) - accel(plain, W, fast_down)).norm(), 0.05);
}

TEST(ReferencePendulum, TensionAtTheBottomOfASwing) {
  // Energy: at the bottom v² = 2 g L (1 − cos θ0), so T = m g (3 − 2 cos θ0).
  const Physics P = no_air();
  const double theta0 = 1.0;
  Simulator sim(P, steady_wind({0, 0}), state_from_angles(P.length_m, theta0, 0, 0, 0));
  // A quarter period of the exact pendulum brings it to the bottom.
  const double quarter =
      std::sqrt(P.length_m / P.gravity_m_s2) * std::comp_ellint_1(std::sin(theta0 / 2));
  sim.advance_to(quarter);
  EXPECT_NEAR(sim.sample().p_m.x(), 0, 1e-9);
  EXPECT_NEAR(sim.sample().tension_n, P.mass_kg * P.gravity_m_s2 * (3 - 2 * std::cos(theta0)),
              1e-9);
  EXPECT_EQ(sim.slack_samples(), 0);
}

TEST(ReferencePendulum, SlackStringIsCounted) {
  // Held high on the upwind side in a strong wind, the drag pushes the ball
  // towards the pivot harder than gravity pulls it out: T = m g cos θ − c W² sin θ.
  const Physics P;
  const double W = 10, theta = 80 * kPi / 180;
  const double c = 0.5 * P.air_density_kg_m3 * P.drag_coefficient * ball_area_m2(P);
  const double expected =
      P.mass_kg * P.gravity_m_s2 * std::cos(theta) - c * W * W * std::sin(theta);
  ASSERT_LT(expected, 0);
  Simulator sim(P, steady_wind({W, 0}), state_from_angles(P.length_m, theta, kPi, 0, 0));
  EXPECT_NEAR(sim.sample().tension_n, expected, 1e-9);
  EXPECT_EQ(sim.slack_samples(), 1);
  EXPECT_EQ(sim.first_slack_t_s(), 0);
  EXPECT_NEAR(sim.min_tension_n(), expected, 1e-9);
  // A swing in still air never goes slack; its lowest tension is at the top.
  Simulator calm(Physics{}, steady_wind({0, 0}), state_from_angles(P.length_m, 0.5, 0, 0, 0));
  for (int k = 1; k <= 100; ++k) calm.advance_to(0.01 * k);
  EXPECT_EQ(calm.slack_samples(), 0);
  EXPECT_NEAR(calm.min_tension_n(), P.mass_kg * P.gravity_m_s2 * std::cos(0.5), 1e-9);
}

TEST(ReferencePendulum, RefusesToPassThePivotsPlane) {
  const Physics P = no_air();
  // Fast enough to swing up past the horizontal.
  Simulator sim(P, steady_wind({0, 0}), state_from_angles(P.length_m, 1.2, 0, 8.0, 0));
  try {
    sim.advance_to(1.0);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal plane"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Simulator(P, steady_wind({0, 0}), State{{0.1, 0, 0.5}, {0, 0, 0}}),
               std::invalid_argument);
}

TEST(ReferencePendulum, AdvanceToSamplesExactlyAtTheRequestedTimes) {
  const Physics P = no_air();
  const State init = state_from_angles(P.length_m, 0.8, 0, 0, 0);
  Simulator a(P, steady_wind({0, 0}), init, 0.25);
  Simulator b(P, steady_wind({0, 0}), init, 0.25);
  for (int k = 1; k <= 40; ++k) a.advance_to(0.25 + 0.0371 * k);
  b.advance_to(0.25 + 0.0371 * 40);
  EXPECT_DOUBLE_EQ(a.time_s(), 0.25 + 0.0371 * 40);
  EXPECT_LT((a.sample().p_m - b.sample().p_m).norm(), 1e-10);
  EXPECT_THROW(a.advance_to(0.3), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::reference
