#include "pipeline/estimate/simulated_history.h"

#include <cmath>
#include <numbers>
#include <random>

#include "pipeline/model/pendulum.h"

namespace windbob::estimate {

SimulatedRun simulate_history(const SimulationSpec& spec) {
  const model::ParamsD& P = spec.params;
  const auto samples = model::simulate(
      P, spec.wind,
      model::state_from_spherical(P.length_m, std::abs(spec.theta0_rad),
                                  spec.theta0_rad < 0 ? std::numbers::pi : 0.0,
                                  spec.theta0_rad < 0 ? -spec.theta_dot0_rad_s
                                                      : spec.theta_dot0_rad_s,
                                  0.0),
      spec.duration_s, 1.0 / spec.fps, 1e-3);
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  SimulatedRun run;
  AngleHistory& h = run.history;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const model::Sample& s = samples[k];
    // Signed angle in the x–z plane and its rate; θ̈ from the Cartesian form.
    const double th = std::atan2(s.p_m.x(), -s.p_m.z());
    const Eigen::Vector3d e_theta(std::cos(th), 0, std::sin(th));
    const double L = s.p_m.norm();
    const Eigen::Vector3d a =
        model::cartesian_acceleration<double>(P, s.p_m, s.v_m_s, s.wind_m_s);
    h.frame.push_back(static_cast<std::int64_t>(k));
    h.t_s.push_back(s.t_s);
    h.theta_rad.push_back(th + spec.theta_noise_rad * noise(rng));
    h.theta_dot_rad_s.push_back(s.v_m_s.dot(e_theta) / L);
    h.theta_ddot_rad_s2.push_back(a.dot(e_theta) / L);
    run.true_theta_rad.push_back(th);
    run.true_wind_m_s.push_back(s.wind_m_s.x());
  }
  return run;
}

}  // namespace windbob::estimate
