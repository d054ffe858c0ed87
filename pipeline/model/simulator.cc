#include "pipeline/model/simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/model/pendulum.h"

namespace windbob::model {

WindFunction constant_wind(const Eigen::Vector2d& wind_m_s) {
  return [wind_m_s](double) { return wind_m_s; };
}

WindFunction ramped_wind(const Eigen::Vector2d& wind_m_s, double start_s, double ramp_s) {
  return [=](double t) -> Eigen::Vector2d {
    if (t <= start_s) return Eigen::Vector2d::Zero();
    if (ramp_s <= 0 || t >= start_s + ramp_s) return wind_m_s;
    const double f = 0.5 - 0.5 * std::cos(std::numbers::pi * (t - start_s) / ramp_s);
    return f * wind_m_s;
  };
}

CartesianState state_from_spherical(double length_m, double theta_rad, double phi_rad,
                                    double theta_dot_rad_s, double phi_dot_rad_s) {
  const double st = std::sin(theta_rad), ct = std::cos(theta_rad);
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  const Eigen::Vector3d n(st * cp, st * sp, -ct);
  const Eigen::Vector3d e_theta(ct * cp, ct * sp, st);
  const Eigen::Vector3d e_phi(-sp, cp, 0);
  CartesianState s;
  s.p_m = length_m * n;
  s.v_m_s = length_m * theta_dot_rad_s * e_theta + length_m * st * phi_dot_rad_s * e_phi;
  return s;
}

Sample make_sample(const ParamsD& params, double t_s, const CartesianState& s,
                   const Eigen::Vector2d& wind_m_s) {
  Sample out;
  out.t_s = t_s;
  out.p_m = s.p_m;
  out.v_m_s = s.v_m_s;
  out.wind_m_s = wind_m_s;
  const double L = s.p_m.norm();
  const Eigen::Vector3d n = s.p_m / L;
  const double horiz = std::hypot(n.x(), n.y());
  out.theta_rad = std::atan2(horiz, -n.z());
  if (horiz > 1e-12) {
    out.phi_rad = std::atan2(n.y(), n.x());
    const double cp = std::cos(out.phi_rad), sp = std::sin(out.phi_rad);
    const double ct = std::cos(out.theta_rad), st = std::sin(out.theta_rad);
    const Eigen::Vector3d e_theta(ct * cp, ct * sp, st);
    const Eigen::Vector3d e_phi(-sp, cp, 0);
    out.theta_dot_rad_s = s.v_m_s.dot(e_theta) / L;
    out.phi_dot_rad_s = s.v_m_s.dot(e_phi) / (L * st);
  } else {
    // At the bottom φ is undefined: report 0 and the speed as θ̇ along x.
    out.phi_rad = 0;
    out.theta_dot_rad_s = s.v_m_s.x() / L;
    out.phi_dot_rad_s = 0;
  }
  out.tension_n = string_tension_n<double>(params, s.p_m, s.v_m_s, wind_m_s);
  return out;
}

Simulator::Simulator(ParamsD params, WindFunction wind, CartesianState initial, double t0_s,
                     double max_step_s)
    : params_(std::move(params)),
      wind_(std::move(wind)),
      state_(std::move(initial)),
      t_s_(t0_s),
      max_step_s_(max_step_s) {
  if (!(params_.length_m > 0)) throw std::invalid_argument("pendulum length must be > 0");
  if (!(max_step_s_ > 0)) throw std::invalid_argument("max_step_s must be > 0");
  // Start exactly on the constraint manifold.
  state_.p_m *= params_.length_m / state_.p_m.norm();
  const Eigen::Vector3d n = state_.p_m / params_.length_m;
  state_.v_m_s -= n * n.dot(state_.v_m_s);
}

void Simulator::rk4_step(double h) {
  const auto f = [&](double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    const Eigen::Vector2d w = wind_(t);
    return cartesian_acceleration<double>(params_, p, v, w);
  };
  const Eigen::Vector3d p = state_.p_m, v = state_.v_m_s;
  const Eigen::Vector3d a1 = f(t_s_, p, v);
  const Eigen::Vector3d v2 = v + 0.5 * h * a1, p2 = p + 0.5 * h * v;
  const Eigen::Vector3d a2 = f(t_s_ + 0.5 * h, p2, v2);
  const Eigen::Vector3d v3 = v + 0.5 * h * a2, p3 = p + 0.5 * h * v2;
  const Eigen::Vector3d a3 = f(t_s_ + 0.5 * h, p3, v3);
  const Eigen::Vector3d v4 = v + h * a3, p4 = p + h * v3;
  const Eigen::Vector3d a4 = f(t_s_ + h, p4, v4);
  state_.p_m = p + h / 6.0 * (v + 2 * v2 + 2 * v3 + v4);
  state_.v_m_s = v + h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
  t_s_ += h;
  // Remove constraint drift: back onto the sphere, velocity into its tangent plane.
  state_.p_m *= params_.length_m / state_.p_m.norm();
  const Eigen::Vector3d n = state_.p_m / params_.length_m;
  state_.v_m_s -= n * n.dot(state_.v_m_s);

  const double tension = string_tension_n<double>(params_, state_.p_m, state_.v_m_s, wind_(t_s_));
  if (!tension_seen_ || tension < slack_.min_tension_n) slack_.min_tension_n = tension;
  tension_seen_ = true;
  if (tension < 0) {
    if (slack_.slack_steps == 0) slack_.first_slack_t_s = t_s_;
    ++slack_.slack_steps;
  }
}

void Simulator::advance_to(double t_s) {
  const double span = t_s - t_s_;
  if (span < -1e-12) throw std::invalid_argument("Simulator::advance_to: time runs backwards");
  if (span <= 0) return;
  const long steps = std::max<long>(1, static_cast<long>(std::ceil(span / max_step_s_ - 1e-9)));
  const double h = span / static_cast<double>(steps);
  for (long i = 0; i < steps; ++i) rk4_step(h);
  t_s_ = t_s;  // no accumulated round-off in the clock
}

Sample Simulator::sample() const { return make_sample(params_, t_s_, state_, wind_(t_s_)); }

std::vector<Sample> simulate(const ParamsD& params, const WindFunction& wind,
                             const CartesianState& initial, double duration_s, double sample_dt_s,
                             double max_step_s, SlackReport* slack) {
  if (!(sample_dt_s > 0)) throw std::invalid_argument("sample interval must be > 0");
  Simulator sim(params, wind, initial, 0.0, max_step_s);
  const long n = static_cast<long>(std::floor(duration_s / sample_dt_s + 1e-9)) + 1;
  std::vector<Sample> out;
  out.reserve(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) {
    sim.advance_to(static_cast<double>(k) * sample_dt_s);
    out.push_back(sim.sample());
  }
  if (slack) *slack = sim.slack();
  return out;
}

}  // namespace windbob::model
