// windbob-diagnose: the discrepancy workflow. Fits the base model to every run
// in a store, measures where model and data disagree, tries each candidate
// physical effect, names the one the data supports with its magnitude and the
// evidence, adds it and repeats until nothing significant is left. Writes the
// tables discrepancy, discrepancy_run, discrepancy_metric and discrepancy_info,
// then estimates every wind run again with the diagnosed model (rows beside the
// base ones in estimate, summary and calibration).

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/diagnose/candidates.h"
#include "pipeline/diagnose/diagnose_stage.h"
#include "pipeline/summary/reestimate_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  std::string effects_help = "candidate effects to try (default: all):";
  for (const auto& c : diagnose::candidate_library()) effects_help += " " + c.effect;
  CLI::App app{
      "Find where the pendulum model and the measured angles disagree, name the missing\n"
      "physical effect with its magnitude ± sigma and the evidence, add it, and show the\n"
      "gap shrink.\n"
      "\n"
      "How it decides, per step (README: \"How the discrepancy workflow decides\"):\n"
      "  - each candidate is refitted with its parameter free; a value outside its\n"
      "    physical domain (C_a, damping, friction, pivot stiffness, jet curvature\n"
      "    >= 0; wake asymmetry in (-1, 1); Reynolds exponent in [-1, 1]) is\n"
      "    rejected as not physical;\n"
      "  - a length offset or frame-rate error beyond 4 sigma of the manifest's\n"
      "    uncertainty (apparatus.string_length_uncertainty_m, default 2 mm;\n"
      "    camera.fps_uncertainty, default 1 %) is rejected as implausible; inside,\n"
      "    (value / sigma)^2 is added to its score;\n"
      "  - score = Delta-BIC (effective sample count) + prior; significant when below\n"
      "    -10, explaining >= 20 % of the excess over the noise floor, and predicting\n"
      "    held-out data >= 2 % better;\n"
      "  - the loop goes on with the best-scoring significant admissible candidate;\n"
      "    those within 10 of its score are 'ambiguous' (with an experiment that would\n"
      "    separate them), the rest 'rejected' with the reason;\n"
      "  - when nothing is significant the diagnosis ends 'none' if the residual is\n"
      "    within 3x the noise floor, else 'unexplained' with the ratio, the runs\n"
      "    that carry it and the kind of term that would fit it.",
      "windbob-diagnose"};
  stages::StageCli cli;
  diagnose::DiagnoseStageOptions o;
  stages::add_stage_options(app, cli, "diagnose again even when inputs are unchanged",
                            "diagnose with only these runs (repeatable; default: every run)");
  app.add_option("--effects", o.effects, effects_help)->delimiter(',');
  app.add_option("--max-steps", o.max_steps, "most effects to add")->check(CLI::PositiveNumber);
  app.add_option("--solver-threads", o.num_threads, "threads of each Ceres solve")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  bool no_reestimate = false;
  app.add_flag("--no-reestimate", no_reestimate,
               "do not estimate the wind runs again with the diagnosed model");
  if (const auto status = stages::parse_command_line(app, argc, argv, cli.verbose)) return *status;
  o.run_ids = cli.run_ids;
  o.force = cli.force;
  return stages::run_on_store(cli, app.get_name(), [&](const store::Database& db) {
    const diagnose::DiagnoseStageOutcome out = diagnose::run_diagnose_stage(db, o);
    for (const auto& w : out.warnings) spdlog::warn("{}", w);
    spdlog::info("{}",
                 out.skipped ? "diagnosis is fresh (inputs unchanged); skipped" : out.message);
    std::cout << out.record.summary;
    if (out.record.elapsed_s) spdlog::info("diagnosed in {:.1f} s", *out.record.elapsed_s);
    if (!no_reestimate) {
      estimate::ReestimateOptions ro;
      ro.force = o.force;
      spdlog::info("reestimate: {}", estimate::run_reestimate_stage(db, ro).message);
    }
    return 0;
  });
}
