// windbob-fit: identifies the drag coefficient C_d (and, on request, other model
// parameters) from the free-swing run(s) in a store by fitting the simulated
// angle history to the measured one, and stores the fit beside the theoretical
// C_d(Re) of a smooth sphere.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/fit/fit_stage.h"
#include "stages/common/store_lock.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Fit the pendulum model to the measured angles of a campaign's free swing(s):\n"
      "C_d plus each run's initial angle and rate, by Ceres with automatic\n"
      "differentiation through the model's integrator. Writes tables fit, fit_info and\n"
      "fit_run (model 'base'); later stages use the newest fit."};
  std::string store_path;
  fit::FitStageOptions o;
  app.add_option("--store", store_path, "the campaign's SQLite store")->required();
  app.add_flag("--with-wind", o.include_wind_runs,
               "also fit the wind runs (each with its own steady wind, after the blower's ramp)");
  app.add_option("--free", o.extra_free,
                 "more global parameters to fit, e.g. length_m, time_scale, added_mass_coeff, "
                 "linear_damping_kg_s")
      ->delimiter(',');
  app.add_option("--run", o.run_ids, "fit only these runs (repeatable)");
  app.add_flag("--force", o.force, "refit even when inputs and settings are unchanged");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto lock = stages::lock_store(store_path);  // one writer per store
    const store::Database db = store::Database::open_existing(store_path);
    const fit::FitStageOutcome out = fit::run_fit_stage(db, o);
    spdlog::info("windbob-fit: fit {}: {}", out.fit.fit_id, out.message);
    if (!out.fit.converged) spdlog::warn("the solver did not converge: {}", out.fit.solver_report);
  } catch (const std::exception& e) {
    std::cerr << "windbob-fit: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
