// windbob-fit: identifies the drag coefficient C_d (and, on request, other model
// parameters) from the free-swing run(s) in a store by fitting the simulated
// angle history to the measured one, and stores the fit beside the theoretical
// C_d(Re) of a smooth sphere.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/fit/fit_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Fit the pendulum model to the measured angles of a campaign's free swing(s):\n"
      "C_d plus each run's initial angle and rate, by Ceres with automatic\n"
      "differentiation through the model's integrator. Writes tables fit, fit_info and\n"
      "fit_run (model 'base'); later stages use the newest fit."};
  std::string store_path;
  fit::FitStageOptions o;
  stages::add_store_option(app, store_path);
  app.add_flag("--with-wind", o.include_wind_runs,
               "also fit the wind runs (each with its own steady wind, after the blower's ramp)");
  app.add_option("--free", o.extra_free,
                 "more global parameters to fit, e.g. length_m, time_scale, added_mass_coeff, "
                 "linear_damping_kg_s")
      ->delimiter(',');
  app.add_option("--run", o.run_ids, "fit only these runs (repeatable)");
  app.add_flag("--force", o.force, "refit even when inputs and settings are unchanged");
  CLI11_PARSE(app, argc, argv);
  return stages::run_on_store(store_path, "windbob-fit", [&](const store::Database& db) {
    const fit::FitStageOutcome out = fit::run_fit_stage(db, o);
    spdlog::info("windbob-fit: fit {}: {}", out.fit.fit_id, out.message);
    if (!out.fit.converged) spdlog::warn("the solver did not converge: {}", out.fit.solver_report);
    return 0;
  });
}
