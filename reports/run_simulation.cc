#include "reports/run_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"
#include "pipeline/model/simulator.h"

namespace windbob::reports {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kOnsetFraction = 0.3;  // of the final deflection

// Signed planar angle and rate from the Cartesian state (θ > 0 towards +x).
void planar_state(const model::CartesianState& s, double* theta, double* theta_dot) {
  const double x = s.p_m.x(), z = s.p_m.z();
  *theta = std::atan2(x, -z);
  *theta_dot = (-z * s.v_m_s.x() + x * s.v_m_s.z()) / (x * x + z * z);
}

// First time θ·sign crosses `level`, or NaN.
double first_crossing(const std::vector<double>& t, const std::vector<double>& theta,
                      double level) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::isfinite(theta[i]) && std::abs(theta[i]) >= std::abs(level) && theta[i] * level > 0)
      return t[i];
  return kNaN;
}

SimulatedRun run_at(const model::ParamsD& params, const std::vector<double>& t_s, double wind,
                    double start_s, double ramp_s) {
  SimulatedRun out;
  out.wind_m_s = wind;
  out.wind_start_s = start_s;
  out.ramp_s = ramp_s;
  if (t_s.empty()) return out;
  const model::WindFunction w = model::ramped_wind({wind, 0.0}, start_s, ramp_s);
  model::Simulator sim(params, w, model::state_from_spherical(params.length_m, 0, 0, 0, 0),
                       t_s.front());
  for (double t : t_s) {
    if (t > sim.time_s()) sim.advance_to(t);
    double theta = 0, theta_dot = 0;
    planar_state(sim.state(), &theta, &theta_dot);
    out.t_s.push_back(t);
    out.theta_rad.push_back(theta);
    out.theta_dot_rad_s.push_back(theta_dot);
    out.theta_ddot_rad_s2.push_back(model::planar_theta_ddot(params, theta, theta_dot, w(t).x()));
  }
  return out;
}

}  // namespace

WindowStats last_window_theta(const store::AngleTrack& track, double window_s) {
  WindowStats s;
  if (track.t_s.empty()) return s;
  const double from = track.t_s.back() - window_s;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    if (track.t_s[i] < from || !std::isfinite(track.theta_rad[i])) continue;
    sum += track.theta_rad[i];
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  for (std::size_t i = 0; i < track.size(); ++i)
    if (track.t_s[i] >= from && std::isfinite(track.theta_rad[i]))
      sum2 += (track.theta_rad[i] - s.mean) * (track.theta_rad[i] - s.mean);
  s.std = s.n > 1 ? std::sqrt(sum2 / (s.n - 1)) : 0;
  return s;
}

SimulatedRun simulate_like_run(const model::ParamsD& params, const store::AngleTrack& track,
                               double wind_m_s, double ramp_s) {
  const std::vector<double>& t = track.t_s;
  if (t.empty()) return run_at(params, t, wind_m_s, 0, ramp_s);
  const double t0 = t.front();
  // When does the measured angle rise through 30 % of its final level?
  // The steady level from the run's end (at most 10 s, less for a short run so
  // that the ramp is left out).
  const WindowStats late = last_window_theta(track, std::min(10.0, 0.4 * (t.back() - t0)));
  const double measured_cross = first_crossing(t, track.theta_rad, kOnsetFraction * late.mean);
  // And the simulation's, with the ramp starting at the first frame?
  const SimulatedRun probe = run_at(params, t, wind_m_s, t0, ramp_s);
  const double theta_eq = model::equilibrium_theta_rad(params, wind_m_s);
  const double sim_cross = first_crossing(t, probe.theta_rad, kOnsetFraction * theta_eq);
  // No visible deflection (0.2°): nothing to align to.
  if (!std::isfinite(measured_cross) || !std::isfinite(sim_cross) || wind_m_s == 0 ||
      std::abs(late.mean) < 0.2 * M_PI / 180)
    return probe;
  const double start = std::max(t0, t0 + (measured_cross - sim_cross));
  return run_at(params, t, wind_m_s, start, ramp_s);
}

}  // namespace windbob::reports
