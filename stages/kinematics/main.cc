// windbob-kinematics: angle histories from the ball detections of a campaign's
// runs — rest position from each run's still start, pivot from the manifest or
// the free swing's arc, θ from the true vertical (θ > 0 downwind), θ̇ and θ̈ by
// differencing and a 2nd-order Butterworth low-pass.

#include <CLI/CLI.hpp>

#include "pipeline/kinematics/kinematics_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Compute θ, θ̇, θ̈ per frame from the detections in a campaign store (tables\n"
      "reference, kinematics, kinematics_filter). A run whose inputs and settings are\n"
      "unchanged is skipped unless --force.",
      "windbob-kinematics"};
  stages::StageCli cli;
  std::string method = "forward_difference_lowpass";
  kinematics::KinematicsStageOptions o;
  const auto add_own = [&] {
    app.add_option("--method", method,
                   "derivatives: forward_difference_lowpass (the paper's: causal, lags) or "
                   "zero_phase (central differences, forward-backward filter)")
        ->check(CLI::IsMember({"forward_difference_lowpass", "zero_phase"}))
        ->capture_default_str();
    app.add_option("--cutoff-hz", o.filter.cutoff_hz, "low-pass cutoff")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
  };
  return stages::per_run_stage_main(argc, argv, app, cli, "recompute even when fresh", add_own,
                                    [&](const store::Database& db, const std::string& id) {
                                      o.force = cli.force;
                                      o.filter.method =
                                          signal::derivative_method_from_string(method);
                                      return kinematics::run_kinematics_stage(db, id, o).message;
                                    });
}
