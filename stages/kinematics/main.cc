// windbob-kinematics: angle histories from the ball detections of a campaign's
// runs — rest position from each run's still start, pivot from the manifest or
// the free swing's arc, θ from the true vertical (θ > 0 downwind), θ̇ and θ̈ by
// differencing and a 2nd-order Butterworth low-pass.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/kinematics/kinematics_stage.h"
#include "pipeline/store/runs.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Compute θ, θ̇, θ̈ per frame from the detections in a campaign store (tables\n"
      "reference, kinematics, kinematics_filter). A run whose inputs and settings are\n"
      "unchanged is skipped unless --force."};
  std::string store_path;
  std::vector<std::string> run_ids;
  std::string method = "forward_difference_lowpass";
  kinematics::KinematicsStageOptions o;
  stages::add_store_option(app, store_path);
  app.add_option("--run", run_ids, "only these runs (repeatable; default: every run)");
  app.add_option("--method", method,
                 "derivatives: forward_difference_lowpass (the paper's: causal, lags) or "
                 "zero_phase (central differences, forward-backward filter)")
      ->check(CLI::IsMember({"forward_difference_lowpass", "zero_phase"}))
      ->capture_default_str();
  app.add_option("--cutoff-hz", o.filter.cutoff_hz, "low-pass cutoff")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--force", o.force, "recompute even when fresh");
  CLI11_PARSE(app, argc, argv);
  o.filter.method = signal::derivative_method_from_string(method);
  return stages::run_on_store(store_path, "windbob-kinematics", [&](const store::Database& db) {
    int failures = 0;
    if (run_ids.empty())
      for (const auto& r : store::list_runs(db)) run_ids.push_back(r.run_id);
    for (const auto& id : run_ids) {
      try {
        spdlog::info("kinematics {}: {}", id, kinematics::run_kinematics_stage(db, id, o).message);
      } catch (const std::exception& e) {
        spdlog::error("kinematics {}: {}", id, e.what());
        ++failures;
      }
    }
    return failures == 0 ? 0 : 1;
  });
}
