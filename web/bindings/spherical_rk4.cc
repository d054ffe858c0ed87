#include "web/bindings/spherical_rk4.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "pipeline/model/pendulum.h"

namespace windbob::web {

namespace {
using State = Eigen::Vector4d;  // θ, φ, θ̇, φ̇

State rate(const model::ParamsD& P, const model::WindFunction& wind, double t, const State& s) {
  double theta_ddot = 0, phi_ddot = 0;
  model::spherical_acceleration<double>(P, s(0), s(1), s(2), s(3), wind(t), &theta_ddot, &phi_ddot);
  return {s(2), s(3), theta_ddot, phi_ddot};
}
}  // namespace

SphericalTrajectory simulate_spherical(const model::ParamsD& P, const model::WindFunction& wind,
                                       double theta0_rad, double phi0_rad, double theta_dot0_rad_s,
                                       double phi_dot0_rad_s, double duration_s, double sample_dt_s,
                                       double max_step_s) {
  SphericalTrajectory out;
  State s(theta0_rad, phi0_rad, theta_dot0_rad_s, phi_dot0_rad_s);
  const long n = static_cast<long>(std::floor(duration_s / sample_dt_s + 1e-9)) + 1;
  double t = 0;
  for (long k = 0; k < n; ++k) {
    const double target = static_cast<double>(k) * sample_dt_s;
    const double span = target - t;
    if (span > 0) {
      const long steps = std::max<long>(1, static_cast<long>(std::ceil(span / max_step_s - 1e-9)));
      const double h = span / static_cast<double>(steps);
      for (long i = 0; i < steps; ++i) {
        const State k1 = rate(P, wind, t, s);
        const State k2 = rate(P, wind, t + 0.5 * h, s + 0.5 * h * k1);
        const State k3 = rate(P, wind, t + 0.5 * h, s + 0.5 * h * k2);
        const State k4 = rate(P, wind, t + h, s + h * k3);
        s += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
      }
      t = target;
    }
    if (out.first_non_finite_t_s < 0 && !s.allFinite()) out.first_non_finite_t_s = target;
    out.t_s.push_back(target);
    // Reported like the Cartesian samples: θ ≥ 0, φ in (−π, π].
    double theta = s(0), phi = s(1);
    if (theta < 0) {
      theta = -theta;
      phi += M_PI;
    }
    out.theta_rad.push_back(theta);
    out.phi_rad.push_back(std::atan2(std::sin(phi), std::cos(phi)));
  }
  return out;
}

}  // namespace windbob::web
