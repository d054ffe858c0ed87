#pragma once
// Fits the planar model's simulated θ(t) to measured θ(t) of one or more runs:
// Ceres, automatic differentiation through the model's RK4 integrator, single
// shooting over a horizon that grows (2 s, 4 s, … the whole window) so that a
// release at 84° converges from a rough start. Missing frames are simply absent
// samples. Which parameters are free is chosen per fit.

#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/parameters.h"

namespace windbob::fit {

// Measured angles of one run inside its fit window; times increase strictly.
struct RunSamples {
  std::string run_id;
  bool wind_run = false;  // false: free swing in still air (W fixed to 0)
  std::vector<double> t_s;
  std::vector<double> theta_rad;
  double wind_guess_m_s = 0;  // start value of the run's wind (wind runs)
};

struct FitOptions {
  model::ParamsD base;      // fixed values and start values
  double time_scale = 1.0;  // start value / fixed value
  std::set<GlobalParam> free_global = {GlobalParam::cd};
  // Lower and upper bounds of free globals, replacing the defaults (C_d in
  // [0.01, 5], L in [0.05, 10] m, time scale in [0.5, 2], C_a in [−20, 20]);
  // an infinite end is no bound. The start value must lie inside.
  std::map<GlobalParam, std::pair<double, double>> bounds;
  std::set<RunParam> free_run = {RunParam::theta0, RunParam::theta_dot0};
  bool free_wind = true;          // the wind of every wind run
  double max_step_s = 1.0 / 150;  // RK4 step bound
  double first_horizon_s = 2.0;   // continuation: 2, 4, 8, … s
  int max_iterations_per_horizon = 60;
  int num_threads = 1;
  // Warm start: each run's nuisance block (same order as the runs); empty means
  // initial_run_values(). With a warm start, first_horizon_s = ∞ skips the
  // continuation.
  std::vector<std::array<double, kNumRunParams>> initial_runs;
};

struct Estimate {
  std::string name;    // parameter name (fit_parameters.h)
  std::string run_id;  // empty for a global parameter
  double value = 0;
  double sigma = 0;  // NaN when the covariance is rank deficient
};

struct RunFitResult {
  std::string run_id;
  std::array<double, kNumRunParams> values{};
  std::vector<double> t_s, residual_rad;  // measured − simulated, per sample
  double rms_rad = 0;
};

struct FitResult {
  std::vector<Estimate> estimates;  // free parameters: globals first, then per run
  Eigen::MatrixXd covariance;       // of `estimates`, same order, scaled by σ̂²
  double cost = 0;                  // Ceres cost ½ Σ r² (rad²)
  double residual_rms_rad = 0;      // pooled over all samples
  long n_samples = 0;
  bool converged = false;
  bool covariance_ok = false;
  std::string brief_report;  // Ceres BriefReport of the final solve
  model::ParamsD params;     // base with the fitted globals written in
  double time_scale = 1.0;
  std::vector<RunFitResult> runs;

  // The estimate of a global parameter, or nullptr when it was not free.
  const Estimate* find(std::string_view name, std::string_view run_id = "") const;
};

// Start values of a run's nuisance block from its first samples (θ0 and θ̇0 by a
// local quadratic fit, offsets 0, wind from the guess).
std::array<double, kNumRunParams> initial_run_values(const RunSamples& run);

// Throws std::invalid_argument for runs without samples or non-increasing time.
FitResult fit_trajectories(const std::vector<RunSamples>& runs, const FitOptions& options);

// θ simulated at the run's sample times with the given parameters (what the fit
// compares with the data), for residuals and figures.
std::vector<double> simulate_run(const model::ParamsD& params, double time_scale,
                                 const std::array<double, kNumRunParams>& run_values,
                                 const std::vector<double>& t_s, double max_step_s = 1.0 / 150);

}  // namespace windbob::fit
