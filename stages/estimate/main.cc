// windbob-estimate: the wind of every wind run from its angle history by the
// paper's three methods (equilibrium, dynamic, EKF) and an RTS smoother, with
// the newest fitted model. Writes tables estimate and estimate_info.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/estimate/estimate_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Estimate the wind at every frame of the wind runs in a store, four ways:\n"
      "  equilibrium   W = sign(θ) sqrt(m g |tan θ| / c), as if the ball hung still\n"
      "  dynamic       W solving the planar equation of motion given θ, θ̇, θ̈ (Ceres least\n"
      "                squares over a few frames; residual stored, outliers flagged)\n"
      "  ekf           sampled-data extended Kalman filter on θ, state [θ, θ̇, W]\n"
      "  ekf_smoothed  Rauch–Tung–Striebel smoothing of the EKF pass (offline)\n"
      "Each with a 1σ uncertainty. The model is the newest windbob-fit result. Angle\n"
      "noise is measured on each run's still start unless given. Runs whose kinematics\n"
      "and settings are unchanged are skipped.",
      "windbob-estimate"};
  stages::StageCli cli;
  estimate::EstimateStageOptions o;
  estimate::EkfOptions& e = o.methods.ekf;
  stages::add_stage_options(app, cli, "recompute even when inputs and settings are unchanged",
                            "estimate only these runs (repeatable; default: every wind run)");
  app.add_option(
      "--cd", o.drag_coefficient,
      "use this drag coefficient with the manifest's apparatus instead of the newest fit");
  app.add_option("--still-s", e.still_duration_s,
                 "length of the still start (ball at rest) that measures the noise, s")
      ->capture_default_str();
  app.add_option("--angle-noise-rad", e.measurement_noise_rad,
                 "σ of the measured θ; 0 measures it on the still start")
      ->capture_default_str();
  app.add_option("--wind-walk", e.wind_walk_m2_s3,
                 "EKF: spectral density of the wind's random walk, (m/s)²/s; larger follows gusts "
                 "faster and is noisier")
      ->capture_default_str();
  app.add_option("--accel-noise", e.accel_noise_rad2_s3,
                 "EKF: spectral density of unmodelled angular acceleration, (rad/s²)²·s")
      ->capture_default_str();
  app.add_option("--initial-wind", e.initial_wind_m_s, "EKF: prior wind, m/s")
      ->capture_default_str();
  app.add_option("--initial-wind-sigma", e.initial_wind_sigma_m_s, "EKF: prior wind σ, m/s")
      ->capture_default_str();
  app.add_option("--gate", e.gate_sigma,
                 "EKF: reject measurements whose innovation exceeds this many σ (0: off)")
      ->capture_default_str();
  app.add_option("--dynamic-window", o.methods.dynamic.window_half_width,
                 "dynamic: frames on each side sharing one W (0: each frame alone)")
      ->capture_default_str();
  app.add_option("--outlier-factor", o.methods.dynamic.outlier_factor,
                 "dynamic: flag frames whose residual exceeds this many σ of θ̈")
      ->capture_default_str();
  if (const auto status = stages::parse_command_line(app, argc, argv, cli.verbose)) return *status;
  o.run_ids = cli.run_ids;
  o.force = cli.force;
  // One still start and one angle noise for every method.
  o.methods.equilibrium.still_duration_s = o.methods.dynamic.still_duration_s = e.still_duration_s;
  o.methods.equilibrium.measurement_noise_rad = e.measurement_noise_rad;

  return stages::run_on_store(cli, app.get_name(), [&](const store::Database& db) {
    int failed = 0;
    for (const auto& r : estimate::run_estimate_stage(db, o)) {
      switch (r.status) {
        case estimate::RunOutcome::Status::kOk:
          spdlog::info("{}: {}", r.run_id, r.message);
          break;
        case estimate::RunOutcome::Status::kSkipped:
          spdlog::info("{}: skipped, {}", r.run_id, r.message);
          break;
        case estimate::RunOutcome::Status::kFailed:
          spdlog::error("{}: {}", r.run_id, r.message);
          ++failed;
          break;
      }
    }
    return failed == 0 ? stages::kExitOk : stages::kExitFailed;
  });
}
