#pragma once
// Angle histories with known truth for the estimators' tests and benchmark: the
// model's Cartesian simulator (an independent code path from the planar form the
// estimators invert), sampled at a frame rate, with seeded Gaussian angle noise.

#include <cstdint>

#include "pipeline/estimate/angle_history.h"
#include "pipeline/model/simulator.h"

namespace windbob::estimate {

struct SimulatedRun {
  AngleHistory history;              // θ noisy; θ̇, θ̈ exact
  std::vector<double> true_wind_m_s; // wind at each frame
  std::vector<double> true_theta_rad;
};

struct SimulationSpec {
  model::ParamsD params;
  model::WindFunction wind = model::constant_wind({0, 0});
  double theta0_rad = 0, theta_dot0_rad_s = 0;
  double duration_s = 10;
  double fps = 30;
  double theta_noise_rad = 0;  // σ of the Gaussian noise added to θ
  std::uint32_t seed = 1;
};

// Planar runs only (the wind along x, no out-of-plane motion). θ̈ is the
// Cartesian acceleration projected on e_θ, divided by L.
SimulatedRun simulate_history(const SimulationSpec& spec);

}  // namespace windbob::estimate
