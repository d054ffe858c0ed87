#pragma once
// Angle histories with known truth for the estimators' tests and benchmark. The
// motion comes from the reference simulator (datasets/reference), which shares no
// code with pipeline/model: the estimators invert the model's planar form, so a
// mistake in it shows up as a disagreement with this truth instead of cancelling.
// Sampled at a frame rate, with seeded Gaussian angle noise.

#include <cstdint>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/estimate/angle_history.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

struct SimulatedRun {
  AngleHistory history;               // θ noisy; θ̇, θ̈ exact
  std::vector<double> true_wind_m_s;  // wind on the jet's axis at each frame
  std::vector<double> true_theta_rad;
};

struct SimulationSpec {
  // How the data is made. Its defaults are the standard ball, the same apparatus
  // as `params` (a test checks so), so the two differ only where a test says.
  reference::Physics truth;
  // What the estimator under test is told (the manifest plus a C_d).
  model::ParamsD params;
  reference::WindFn wind = reference::steady_wind({0, 0});
  double theta0_rad = 0, theta_dot0_rad_s = 0;
  double duration_s = 10;
  double fps = 30;
  double theta_noise_rad = 0;  // σ of the Gaussian noise added to θ
  std::uint32_t seed = 1;
  // The reference integrator's; looser is faster where the wind has kinks (gusts
  // on a grid), and 1e-8 still keeps θ far below any tracking noise.
  reference::Tolerances tolerances;
};

// Planar runs only (the wind along x, no out-of-plane motion). θ is the signed
// angle atan2(x, −z); θ̈ the reference's acceleration projected on e_θ, over L.
SimulatedRun simulate_history(const SimulationSpec& spec);

// The base-model parameters that describe `truth`'s apparatus and constant C_d
// (its effects are not carried over: a model told these has no effect terms).
model::ParamsD base_params_of(const reference::Physics& truth);

}  // namespace windbob::estimate
