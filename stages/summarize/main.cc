// windbob-summarize: per wind run and method, the mean and std of the wind over
// the run's last seconds beside the anemometer, and the throttle → wind
// calibration line per method. Prints the per-throttle table.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/store/runs.h"
#include "pipeline/summary/summarize_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Summarise a campaign's wind estimates: for every wind run and method the mean\n"
      "and standard deviation over the run's last --window-s seconds, the anemometer's\n"
      "over the same window (its CSV log, or the single reading of the manifest), and a\n"
      "least-squares line wind = intercept + slope · throttle per method with standard\n"
      "errors. A run shorter than the window gets no summary and a warning. Writes\n"
      "tables anemometer, summary and calibration; prints the per-throttle table.",
      "windbob-summarize"};
  stages::StageCli cli;
  estimate::SummarizeOptions o;
  stages::add_stage_options(app, cli, "recompute even when inputs are unchanged",
                            "summarise only these runs, the calibration line fitted over them "
                            "(repeatable; default: every wind run)");
  app.add_option("--window-s", o.window_s, "summary window at the end of each run, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  if (const auto status = stages::parse_command_line(app, argc, argv, cli.verbose)) return *status;
  o.run_ids = cli.run_ids;
  o.force = cli.force;
  return stages::run_on_store(cli, app.get_name(), [&](const store::Database& db) {
    const estimate::SummarizeOutcome out = estimate::run_summarize_stage(db, o);
    for (const std::string& w : out.warnings) spdlog::warn("{}", w);
    spdlog::info("{}", out.message);
    std::cout << estimate::format_summary_table(store::list_runs(db), out.summaries,
                                                out.calibrations);
    return 0;
  });
}
