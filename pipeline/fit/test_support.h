#pragma once
// Test helpers: simulated angle histories with known truth, from the reference
// simulator (datasets/reference: another formulation and integrator, sharing no
// code with the model the fit integrates).

#include <cmath>
#include <random>
#include <string>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/fit/trajectory_fit.h"

namespace windbob::fit::testing {

struct SimulatedRun {
  std::string run_id = "run";
  double theta0_rad = 0;
  double wind_m_s = 0;       // steady wind after the ramp
  double wind_y_m_s = 0;     // out-of-plane component
  double wind_start_s = -1;  // < 0: wind from t = 0 without ramp
  double wind_ramp_s = 1.0;
  double duration_s = 30;
  double fps = 30;
  double noise_rad = 0.02 * std::acos(-1.0) / 180;
  unsigned seed = 1;
  int drop_every = 0;       // every n-th frame missing (0: none)
  double time_scale = 1.0;  // true time per stated time (frame-rate error)
};

// Stated times and signed in-plane angles θ = atan2(x, −z) (+ φ = atan2(y, x')).
inline RunSamples simulate_run_samples(const reference::Physics& truth, const SimulatedRun& s,
                                       std::vector<double>* phi_rad = nullptr) {
  const reference::WindFn wind =
      s.wind_start_s < 0
          ? reference::steady_wind({s.wind_m_s, s.wind_y_m_s})
          : reference::ramped_wind({s.wind_m_s, s.wind_y_m_s}, s.wind_start_s, s.wind_ramp_s);
  const auto states =
      reference::simulate(truth, wind,
                          reference::state_from_angles(truth.length_m, s.theta0_rad, 0, 0, 0),
                          s.duration_s * s.time_scale, s.time_scale / s.fps);
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.noise_rad);
  RunSamples r;
  r.run_id = s.run_id;
  r.wind_run = s.wind_m_s != 0;
  r.wind_guess_m_s = s.wind_m_s * 0.9;
  for (size_t k = 0; k < states.size(); ++k) {
    const double n1 = noise(rng), n2 = noise(rng);
    if (s.drop_every > 0 && static_cast<int>(k % static_cast<size_t>(s.drop_every)) == 3) continue;
    r.t_s.push_back(static_cast<double>(k) / s.fps);
    const Eigen::Vector3d& p = states[k].p_m;
    r.theta_rad.push_back(std::atan2(p.x(), -p.z()) + n1);
    if (phi_rad) phi_rad->push_back(std::atan2(p.y(), std::hypot(p.x(), p.z())) + n2);
  }
  return r;
}

// What a fit is told before it starts: the base model of the truth's apparatus.
using estimate::base_params_of;

}  // namespace windbob::fit::testing
