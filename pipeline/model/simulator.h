#pragma once
// Fixed-step RK4 simulation of the Cartesian model with the constraint |p| = L
// restored after every step, and a wind that may vary in time (the blower ramps
// up, turbulence). Slack string is detected and reported, never silently ignored.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::model {

// Horizontal wind at the rest height at time t.
using WindFunction = std::function<Eigen::Vector2d(double t_s)>;

WindFunction constant_wind(const Eigen::Vector2d& wind_m_s);
// Still air until start_s, then a smooth (cosine) ramp to wind_m_s over ramp_s.
WindFunction ramped_wind(const Eigen::Vector2d& wind_m_s, double start_s, double ramp_s);

struct CartesianState {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
};

// State from spherical coordinates (θ from the downward vertical, φ from x).
CartesianState state_from_spherical(double length_m, double theta_rad, double phi_rad,
                                    double theta_dot_rad_s, double phi_dot_rad_s);

// Everything a caller may want at one instant.
struct Sample {
  double t_s = 0;
  Eigen::Vector3d p_m, v_m_s;
  double theta_rad = 0, phi_rad = 0;  // φ is 0 while θ = 0 (undefined there)
  double theta_dot_rad_s = 0, phi_dot_rad_s = 0;
  Eigen::Vector2d wind_m_s;
  double tension_n = 0;
};

Sample make_sample(const ParamsD& params, double t_s, const CartesianState& s,
                   const Eigen::Vector2d& wind_m_s);

struct SlackReport {
  long slack_steps = 0;         // integration steps that ended with T < 0
  double first_slack_t_s = -1;  // −1: never slack
  double min_tension_n = 0;
};

class Simulator {
 public:
  // max_step_s bounds the RK4 step; 1 ms keeps the free swing from 84° accurate
  // to well below a pixel.
  Simulator(ParamsD params, WindFunction wind, CartesianState initial, double t0_s = 0,
            double max_step_s = 1e-3);

  // Integrates to t_s (≥ the current time) in equal steps no longer than max_step.
  void advance_to(double t_s);
  Sample sample() const;
  const CartesianState& state() const { return state_; }
  double time_s() const { return t_s_; }
  const SlackReport& slack() const { return slack_; }
  const ParamsD& params() const { return params_; }

 private:
  void rk4_step(double h);
  ParamsD params_;
  WindFunction wind_;
  CartesianState state_;
  double t_s_;
  double max_step_s_;
  SlackReport slack_;
  bool tension_seen_ = false;
};

// Samples at t0 + k·dt for k = 0..floor(duration/dt).
std::vector<Sample> simulate(const ParamsD& params, const WindFunction& wind,
                             const CartesianState& initial, double duration_s, double sample_dt_s,
                             double max_step_s = 1e-3, SlackReport* slack = nullptr);

}  // namespace windbob::model
