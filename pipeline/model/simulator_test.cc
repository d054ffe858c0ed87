// The simulator against analytic oracles: periods, energy, the constraint,
// equilibrium and the linearised frequency and damping about it, symmetry.

#include "pipeline/model/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"

namespace windbob::model {
namespace {

ParamsD no_drag() {
  ParamsD P;
  P.drag_coefficient = 0;
  return P;
}

// Signed angle in the x–z plane (Sample::theta_rad is the polar angle, ≥ 0).
double planar_theta(const Sample& s) { return std::atan2(s.p_m.x(), -s.p_m.z()); }

// Times at which θ − level crosses zero upwards, linearly interpolated.
std::vector<double> upward_crossings(const std::vector<Sample>& s, double level) {
  std::vector<double> t;
  for (size_t i = 1; i < s.size(); ++i) {
    const double a = planar_theta(s[i - 1]) - level, b = planar_theta(s[i]) - level;
    if (a < 0 && b >= 0) t.push_back(s[i - 1].t_s + (s[i].t_s - s[i - 1].t_s) * (-a) / (b - a));
  }
  return t;
}

double mean_period(const std::vector<double>& crossings) {
  if (crossings.size() < 2) return std::nan("");
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

// Crossings need the sampled θ to be smooth: sample finely.
constexpr double kFine_s = 1e-3;

TEST(Simulator, SmallAngleSwingHasPeriodTwoPiRootLOverG) {
  const ParamsD P = no_drag();
  const double theta0 = 0.01;
  const auto s = simulate(P, constant_wind({0, 0}),
                          state_from_spherical(P.length_m, theta0, 0, 0, 0), 20.0, kFine_s);
  const double period = mean_period(upward_crossings(s, 0.0));
  const double expected = 2 * std::numbers::pi * std::sqrt(P.length_m / P.gravity_m_s2);
  // The finite amplitude adds θ0²/16 ≈ 6e-6; crossings are interpolated to ~1e-7 s.
  EXPECT_NEAR(period / expected, 1.0, 2e-5);
}

TEST(Simulator, LargeAmplitudePeriodMatchesTheEllipticIntegral) {
  const ParamsD P = no_drag();
  for (double deg : {30.0, 84.0, 120.0}) {
    const double theta0 = deg * std::numbers::pi / 180;
    const auto s = simulate(P, constant_wind({0, 0}),
                            state_from_spherical(P.length_m, theta0, 0, 0, 0), 12.0, kFine_s);
    const double period = mean_period(upward_crossings(s, 0.0));
    EXPECT_NEAR(period / large_amplitude_period_s(P, theta0), 1.0, 1e-5) << deg << "°";
  }
}

TEST(Simulator, EnergyIsConservedWithoutDragAndConstraintHeldOver60s) {
  const ParamsD P = no_drag();
  // A genuinely 3-D swing: out-of-plane velocity, passing near the bottom.
  const CartesianState init = state_from_spherical(P.length_m, 1.2, 0.3, 0.5, 1.1);
  const auto energy = [&](const Sample& s) {
    return 0.5 * P.ball_mass_kg * s.v_m_s.squaredNorm() +
           P.ball_mass_kg * P.gravity_m_s2 * s.p_m.z();
  };
  const auto s = simulate(P, constant_wind({0, 0}), init, 60.0, 0.01);
  const double e0 = energy(s.front());
  const double scale = P.ball_mass_kg * P.gravity_m_s2 * P.length_m;
  double worst_energy = 0, worst_length = 0;
  for (const Sample& x : s) {
    worst_energy = std::max(worst_energy, std::abs(energy(x) - e0) / scale);
    worst_length = std::max(worst_length, std::abs(x.p_m.norm() / P.length_m - 1));
  }
  EXPECT_LT(worst_energy, 1e-8);
  EXPECT_LT(worst_length, 1e-9);
}

TEST(Simulator, SettlesAtTheAnalyticEquilibrium) {
  const ParamsD P;
  for (double W : {1.35, 4.35, 6.7}) {
    // σ ≈ 0.17 /s at 1.35 m/s: 90 s leaves e^−15 of the start-up swing.
    const auto s = simulate(P, constant_wind({W, 0}), state_from_spherical(P.length_m, 0, 0, 0, 0),
                            90.0, 0.05);
    const double c = P.drag_constant_kg_m();
    const double expected = std::atan(c * W * W / (P.ball_mass_kg * P.gravity_m_s2));
    EXPECT_NEAR(s.back().theta_rad, expected, 1e-6) << "W = " << W;
    EXPECT_NEAR(s.back().phi_rad, 0.0, 1e-12);
  }
}

TEST(Simulator, SmallOscillationFrequencyAndDecayMatchTheLinearisation) {
  const ParamsD P;
  for (double W : {1.35, 3.0, 6.7}) {
    const SmallOscillation lin = small_oscillation(P, W);
    const double amp = 2e-3;
    const auto s =
        simulate(P, constant_wind({W, 0}),
                 state_from_spherical(P.length_m, lin.theta_eq_rad + amp, 0, 0, 0), 8.0, kFine_s);
    const auto cross = upward_crossings(s, lin.theta_eq_rad);
    ASSERT_GE(cross.size(), 3u);
    const double omega_d = 2 * std::numbers::pi / mean_period(cross);
    EXPECT_NEAR(omega_d / lin.omega_d_rad_s, 1.0, 2e-3) << "W = " << W;
    // Envelope: successive maxima of θ − θ_eq decay as exp(−σ t).
    std::vector<std::pair<double, double>> peaks;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
      const double d = s[i].theta_rad - lin.theta_eq_rad;
      if (d > s[i - 1].theta_rad - lin.theta_eq_rad && d >= s[i + 1].theta_rad - lin.theta_eq_rad &&
          d > 0)
        peaks.emplace_back(s[i].t_s, d);
    }
    ASSERT_GE(peaks.size(), 3u);
    const auto& a = peaks[0];
    const auto& b = peaks[2];
    const double sigma = std::log(a.second / b.second) / (b.first - a.first);
    EXPECT_NEAR(sigma / lin.sigma_1_s, 1.0, 2e-2) << "W = " << W;
  }
}

TEST(Simulator, LowWindDampedFrequencyFallsBelowStillAir) {
  // docs/physics.md: at low wind ω_d = sqrt(ω0² − σ²) can be below sqrt(g/L).
  const ParamsD P;
  const SmallOscillation lin = small_oscillation(P, 1.35);
  EXPECT_LT(lin.omega_d_rad_s, std::sqrt(P.gravity_m_s2 / P.length_m));
  EXPECT_GT(lin.omega0_rad_s, std::sqrt(P.gravity_m_s2 / P.length_m));
}

TEST(Simulator, WindAlongYGivesTheSameMotionRotatedBy90Degrees) {
  const ParamsD P;
  const CartesianState a = state_from_spherical(P.length_m, 0.5, 0.2, 0.4, -0.7);
  CartesianState b;
  const auto rot = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(-v.y(), v.x(), v.z()); };
  b.p_m = rot(a.p_m);
  b.v_m_s = rot(a.v_m_s);
  const auto sa = simulate(P, ramped_wind({3.5, 0}, 0.5, 1.0), a, 10.0, 0.05);
  const auto sb = simulate(P, ramped_wind({0, 3.5}, 0.5, 1.0), b, 10.0, 0.05);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    EXPECT_LT((rot(sa[i].p_m) - sb[i].p_m).norm(), 1e-12);
    EXPECT_NEAR(sa[i].theta_rad, sb[i].theta_rad, 1e-10);
  }
}

TEST(Simulator, PlanarStartStaysInThePlaneAndMatchesPlanarRk4) {
  const ParamsD P;
  const double W = 3.0;
  const auto s = simulate(P, constant_wind({W, 0}), state_from_spherical(P.length_m, 0.3, 0, -1, 0),
                          5.0, 0.01);
  double th = 0.3, thd = -1.0;
  const double h = 1e-3;
  for (size_t k = 1; k < s.size(); ++k) {
    for (int j = 0; j < 10; ++j) planar_rk4_step<double>(P, W, h, &th, &thd);
    EXPECT_NEAR(s[k].p_m.y(), 0.0, 1e-14);
    EXPECT_NEAR(planar_theta(s[k]), th, 1e-9) << "t = " << s[k].t_s;
  }
}

TEST(Simulator, SlackStringIsReported) {
  // Released at 120° from rest, the ball is above the pivot: T < 0 at once.
  const ParamsD P = no_drag();
  SlackReport slack;
  simulate(P, constant_wind({0, 0}), state_from_spherical(P.length_m, 2.1, 0, 0, 0), 1.0, 0.01,
           1e-3, &slack);
  EXPECT_GT(slack.slack_steps, 0);
  EXPECT_NEAR(slack.first_slack_t_s, 1e-3, 1e-9);
  EXPECT_LT(slack.min_tension_n, 0);
  // The free swing from 84° never goes slack.
  SlackReport ok;
  simulate(P, constant_wind({0, 0}),
           state_from_spherical(P.length_m, 84 * std::numbers::pi / 180, 0, 0, 0), 5.0, 0.01, 1e-3,
           &ok);
  EXPECT_EQ(ok.slack_steps, 0);
}

TEST(Simulator, RampedWindIsStillThenRisesSmoothly) {
  const WindFunction w = ramped_wind({4.0, 0}, 2.0, 1.0);
  EXPECT_EQ(w(1.9).x(), 0.0);
  EXPECT_NEAR(w(2.5).x(), 2.0, 1e-12);
  EXPECT_EQ(w(3.5).x(), 4.0);
}

}  // namespace
}  // namespace windbob::model
