#include "datasets/reference/reference_pendulum.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "datasets/reference/forces.h"

namespace windbob::reference {

namespace odeint = boost::numeric::odeint;

namespace {

// (x, y, ẋ, ẏ): the bob's horizontal position and velocity.
using Coords = std::array<double, 4>;
using Stepper = odeint::runge_kutta_dopri5<Coords>;
using DenseStepper = odeint::result_of::make_dense_output<Stepper>::type;

// Step of the central difference for dw/dt: well inside the gusts' 5 ms grid.
constexpr double kWindRateStep_s = 1e-4;
// The coordinates z = −sqrt(L² − |q|²) fail as the bob nears the pivot's plane.
constexpr double kMinDepthFraction = 1e-3;

// Lagrange's equations in q = (x, y): T = ½ m_i |J q̇|², so
//   m_i (I + q qᵀ/h²) q̈ = Jᵀ F + Q_k − m_i (q/h)(|q̇|²/h + (q·q̇)²/h³)
// with J = [I; qᵀ/h], h = sqrt(L² − |q|²) and Q_k = −k θ ∂θ/∂q the stiffness.
struct Kinematics {
  Eigen::Vector2d q, qd;
  double h = 0;
  Eigen::Vector3d p, v;
  double pz_velocity_term = 0;  // p̈_z − (q·q̈)/h

  Kinematics(const Physics& P, const Coords& x) : q(x[0], x[1]), qd(x[2], x[3]) {
    const double L = P.length_m;
    const double h2 = L * L - q.squaredNorm();
    if (!(h2 > kMinDepthFraction * kMinDepthFraction * L * L))
      throw std::runtime_error(
          "reference::Simulator: the bob reached the pivot's horizontal plane (theta near 90 deg); "
          "the coordinates z = -sqrt(L^2 - |q|^2) cannot describe this motion");
    h = std::sqrt(h2);
    const double qqd = q.dot(qd);
    p = {q.x(), q.y(), -h};
    v = {qd.x(), qd.y(), qqd / h};
    pz_velocity_term = qd.squaredNorm() / h + qqd * qqd / (h * h * h);
  }
};

// −k θ ∂θ/∂q with θ = asin(|q|/L): ∂θ/∂q = q / (|q| h).
Eigen::Vector2d stiffness_force(const Physics& P, const Kinematics& k) {
  if (P.pivot_stiffness_n_m_rad == 0) return Eigen::Vector2d::Zero();
  const double r = k.q.norm();
  const double L = P.length_m;
  const double theta = std::atan2(r, k.h);
  // θ/r → (1 + r²/(6L²))/L as r → 0.
  const double theta_over_r = r < 1e-6 * L ? (1 + r * r / (6 * L * L)) / L : theta / r;
  return -P.pivot_stiffness_n_m_rad * theta_over_r * k.q / k.h;
}

Eigen::Vector2d wind_rate(const Physics& P, const WindFn& wind, double t) {
  if (!detail::needs_wind_rate(P)) return Eigen::Vector2d::Zero();
  return (wind(t + kWindRateStep_s) - wind(t - kWindRateStep_s)) / (2 * kWindRateStep_s);
}

struct Evaluation {
  Kinematics k;
  Eigen::Vector3d force_n;
  Eigen::Vector2d qdd;
  Eigen::Vector2d wind_m_s;
};

Evaluation evaluate(const Physics& P, const WindFn& wind, const Coords& x, double t) {
  Kinematics k(P, x);
  const Eigen::Vector2d w = wind(t);
  const Eigen::Vector3d F = detail::external_force_n(P, k.p, k.v, w, wind_rate(P, wind, t));
  const double m = detail::inertial_mass_kg(P);
  const Eigen::Vector2d lever = k.q / k.h;  // the z row of J, transposed
  Eigen::Matrix2d M = m * (Eigen::Matrix2d::Identity() + lever * lever.transpose());
  const Eigen::Vector2d rhs =
      F.head<2>() + lever * F.z() + stiffness_force(P, k) - m * lever * k.pz_velocity_term;
  const Eigen::Vector2d qdd = M.llt().solve(rhs);
  return {k, F, qdd, w};
}

double tension_n(const Physics& P, const Evaluation& e) {
  const Eigen::Vector3d n = e.k.p / P.length_m;
  return n.dot(e.force_n) + detail::inertial_mass_kg(P) * e.k.v.squaredNorm() / P.length_m;
}

}  // namespace

State state_from_angles(double length_m, double theta_rad, double phi_rad, double theta_dot_rad_s,
                        double phi_dot_rad_s) {
  const double st = std::sin(theta_rad), ct = std::cos(theta_rad);
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  State s;
  s.p_m = length_m * Eigen::Vector3d(st * cp, st * sp, -ct);
  s.v_m_s = length_m * theta_dot_rad_s * Eigen::Vector3d(ct * cp, ct * sp, st) +
            length_m * st * phi_dot_rad_s * Eigen::Vector3d(-sp, cp, 0);
  return s;
}

struct Simulator::Impl {
  Physics physics;
  WindFn wind;
  Tolerances tol;
  DenseStepper stepper;
  Coords x{};
  double t_s = 0;
  long slack = 0;
  double first_slack_t_s = -1;
  double min_tension_n = 0;
  bool tension_seen = false;

  Impl(Physics P, WindFn w, const State& initial, double t0, Tolerances tolerances)
      : physics(std::move(P)),
        wind(std::move(w)),
        tol(tolerances),
        stepper(odeint::make_dense_output(tol.absolute, tol.relative, tol.max_step_s, Stepper())),
        t_s(t0) {
    if (!(physics.length_m > 0))
      throw std::invalid_argument("reference::Simulator: length must be > 0");
    if (!(tol.max_step_s > 0))
      throw std::invalid_argument("reference::Simulator: max_step_s must be > 0");
    if (!(initial.p_m.z() < 0))
      throw std::invalid_argument("reference::Simulator: the bob must start below the pivot");
    // Onto the sphere |p| = L; only the tangential part of the velocity counts.
    const Eigen::Vector3d n = initial.p_m.normalized();
    const Eigen::Vector3d p = physics.length_m * n;
    const Eigen::Vector3d v = initial.v_m_s - n * n.dot(initial.v_m_s);
    x = {p.x(), p.y(), v.x(), v.y()};
    stepper.initialize(x, t0, std::min(1e-4, tol.max_step_s));
    record_tension();
  }

  void operator()(const Coords& c, Coords& dcdt, double t) const {
    const Evaluation e = evaluate(physics, wind, c, t);
    dcdt = {c[2], c[3], e.qdd.x(), e.qdd.y()};
  }

  void record_tension() {
    const double T = tension_n(physics, evaluate(physics, wind, x, t_s));
    if (!tension_seen || T < min_tension_n) min_tension_n = T;
    tension_seen = true;
    if (T < 0) {
      if (slack == 0) first_slack_t_s = t_s;
      ++slack;
    }
  }

  void advance_to(double t) {
    if (t < t_s - 1e-12)
      throw std::invalid_argument("reference::Simulator::advance_to: time runs backwards");
    if (t <= t_s) return;
    while (stepper.current_time() < t) stepper.do_step(std::ref(*this));
    stepper.calc_state(t, x);
    t_s = t;
    record_tension();
  }

  Sample sample() const {
    const Evaluation e = evaluate(physics, wind, x, t_s);
    Sample s;
    s.t_s = t_s;
    s.p_m = e.k.p;
    s.v_m_s = e.k.v;
    const Eigen::Vector2d lever = e.k.q / e.k.h;
    s.a_m_s2 = {e.qdd.x(), e.qdd.y(), lever.dot(e.qdd) + e.k.pz_velocity_term};
    s.wind_m_s = e.wind_m_s;
    s.tension_n = tension_n(physics, e);
    return s;
  }
};

Simulator::Simulator(Physics physics, WindFn wind, State initial, double t0_s, Tolerances tol)
    : impl_(std::make_shared<Impl>(std::move(physics), std::move(wind), initial, t0_s, tol)) {}

void Simulator::advance_to(double t_s) { impl_->advance_to(t_s); }
Sample Simulator::sample() const { return impl_->sample(); }
double Simulator::time_s() const { return impl_->t_s; }
long Simulator::slack_samples() const { return impl_->slack; }
double Simulator::first_slack_t_s() const { return impl_->first_slack_t_s; }
double Simulator::min_tension_n() const { return impl_->min_tension_n; }
const Physics& Simulator::physics() const { return impl_->physics; }

std::vector<Sample> simulate(const Physics& physics, const WindFn& wind, const State& initial,
                             double duration_s, double sample_dt_s, Tolerances tol) {
  if (!(sample_dt_s > 0))
    throw std::invalid_argument("reference::simulate: sample interval must be > 0");
  Simulator sim(physics, wind, initial, 0.0, tol);
  std::vector<Sample> out(static_cast<size_t>(std::floor(duration_s / sample_dt_s + 1e-9)) + 1);
  // Each sample time from its index, so no round-off accumulates in the clock.
  std::generate(out.begin(), out.end(), [&sim, sample_dt_s, k = 0L]() mutable {
    sim.advance_to(static_cast<double>(k++) * sample_dt_s);
    return sim.sample();
  });
  return out;
}

double equilibrium_theta_rad(const Physics& physics, double wind_m_s) {
  if (wind_m_s == 0) return 0;
  const double L = physics.length_m;
  const Eigen::Vector2d w(wind_m_s, 0);
  // Generalised force along θ in the x–z plane at rest: L F·e_θ − k θ.
  const auto tangential = [&](double theta) {
    const Eigen::Vector3d p = L * Eigen::Vector3d(std::sin(theta), 0, -std::cos(theta));
    const Eigen::Vector3d e_theta(std::cos(theta), 0, std::sin(theta));
    const Eigen::Vector3d F =
        detail::external_force_n(physics, p, Eigen::Vector3d::Zero(), w, Eigen::Vector2d::Zero());
    return L * F.dot(e_theta) - physics.pivot_stiffness_n_m_rad * theta;
  };
  const double lo = 0, hi = std::numbers::pi / 2 - kMinDepthFraction;
  const double f_lo = tangential(lo), f_hi = tangential(hi);
  if (f_lo == 0) return 0;
  if ((f_lo > 0) == (f_hi > 0))
    throw std::runtime_error(
        "reference::equilibrium_theta_rad: no equilibrium below the pivot's plane for " +
        std::to_string(wind_m_s) + " m/s");
  boost::uintmax_t iterations = 200;
  const auto [a, b] =
      boost::math::tools::toms748_solve(tangential, lo, hi, f_lo, f_hi,
                                        boost::math::tools::eps_tolerance<double>(52), iterations);
  return 0.5 * (a + b);
}

}  // namespace windbob::reference
