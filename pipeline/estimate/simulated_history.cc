#include "pipeline/estimate/simulated_history.h"

#include <cmath>
#include <numbers>
#include <random>

namespace windbob::estimate {

SimulatedRun simulate_history(const SimulationSpec& spec) {
  const reference::Physics& P = spec.truth;
  // A negative start angle is the same swing mirrored: φ = π.
  const bool mirrored = spec.theta0_rad < 0;
  const reference::State start =
      reference::state_from_angles(P.length_m, std::abs(spec.theta0_rad),
                                   mirrored ? std::numbers::pi : 0.0,
                                   mirrored ? -spec.theta_dot0_rad_s : spec.theta_dot0_rad_s, 0.0);
  const auto samples =
      reference::simulate(P, spec.wind, start, spec.duration_s, 1.0 / spec.fps, spec.tolerances);
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  SimulatedRun run;
  AngleHistory& h = run.history;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const reference::Sample& s = samples[k];
    const double th = std::atan2(s.p_m.x(), -s.p_m.z());
    const Eigen::Vector3d e_theta(std::cos(th), 0, std::sin(th));
    const double L = s.p_m.norm();
    h.frame.push_back(static_cast<std::int64_t>(k));
    h.t_s.push_back(s.t_s);
    h.theta_rad.push_back(th + spec.theta_noise_rad * noise(rng));
    h.theta_dot_rad_s.push_back(s.v_m_s.dot(e_theta) / L);
    h.theta_ddot_rad_s2.push_back(s.a_m_s2.dot(e_theta) / L);
    run.true_theta_rad.push_back(th);
    run.true_wind_m_s.push_back(s.wind_m_s.x());
  }
  return run;
}

model::ParamsD base_params_of(const reference::Physics& truth) {
  model::ParamsD p;
  p.ball_mass_kg = truth.mass_kg;
  p.ball_diameter_m = truth.diameter_m;
  p.length_m = truth.length_m;
  p.air_density_kg_m3 = truth.air_density_kg_m3;
  p.air_viscosity_pa_s = truth.air_viscosity_pa_s;
  p.gravity_m_s2 = truth.gravity_m_s2;
  p.drag_coefficient = truth.drag_coefficient;
  return p;
}

}  // namespace windbob::estimate
