#pragma once
// RK4 of the spherical (textbook) form, model::spherical_acceleration, for the
// page's comparison with the Cartesian simulator. The model integrates only the
// Cartesian form (it has no pole); this exists to show why: near θ = 0 the
// φ equation divides by sin θ and the integration breaks down.

#include <vector>

#include "pipeline/model/parameters.h"
#include "pipeline/model/simulator.h"

namespace windbob::web {

struct SphericalTrajectory {
  std::vector<double> t_s, theta_rad, phi_rad;
  // First sample time at which the state stopped being finite; −1 if never.
  double first_non_finite_t_s = -1;
};

// Samples at k·sample_dt_s, each interval in equal RK4 steps no longer than
// max_step_s, the same time grid as model::simulate.
SphericalTrajectory simulate_spherical(const model::ParamsD& params,
                                       const model::WindFunction& wind, double theta0_rad,
                                       double phi0_rad, double theta_dot0_rad_s,
                                       double phi_dot0_rad_s, double duration_s, double sample_dt_s,
                                       double max_step_s);

}  // namespace windbob::web
