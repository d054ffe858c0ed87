// windbob-fit: identifies the drag coefficient C_d (and, on request, other model
// parameters) from the free-swing run(s) in a store by fitting the simulated
// angle history to the measured one, and stores the fit beside the theoretical
// C_d(Re) of a smooth sphere.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "pipeline/fit/fit_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Fit the pendulum model to the measured angles of a campaign's free swing(s):\n"
      "C_d plus each run's initial angle and rate, by Ceres with automatic\n"
      "differentiation through the model's integrator. Writes tables fit, fit_info and\n"
      "fit_run (model 'base'); later stages use the newest fit.",
      "windbob-fit"};
  stages::StageCli cli;
  fit::FitStageOptions o;
  stages::add_stage_options(app, cli, "refit even when inputs and settings are unchanged",
                            "fit only these runs (repeatable; default: every free swing, with "
                            "--with-wind every run)");
  app.add_flag("--with-wind", o.include_wind_runs,
               "also fit the wind runs (each with its own steady wind, after the blower's ramp)");
  app.add_option("--free", o.extra_free,
                 "more global parameters to fit, e.g. length_m, time_scale, added_mass_coeff, "
                 "linear_damping_kg_s")
      ->delimiter(',');
  if (const auto status = stages::parse_command_line(app, argc, argv, cli.verbose)) return *status;
  o.run_ids = cli.run_ids;
  o.force = cli.force;
  return stages::run_on_store(cli, app.get_name(), [&](const store::Database& db) {
    const fit::FitStageOutcome out = fit::run_fit_stage(db, o);
    spdlog::info("fit {}: {}", out.fit.fit_id, out.message);
    if (!out.fit.converged) spdlog::warn("the solver did not converge: {}", out.fit.solver_report);
    return 0;
  });
}
