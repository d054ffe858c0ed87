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
      "tables anemometer, summary and calibration; prints the per-throttle table."};
  std::string store_path;
  estimate::SummarizeOptions o;
  stages::add_store_option(app, store_path);
  app.add_option("--window-s", o.window_s, "summary window at the end of each run, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--force", o.force, "recompute even when inputs are unchanged");
  CLI11_PARSE(app, argc, argv);
  return stages::run_on_store(store_path, "windbob-summarize", [&](const store::Database& db) {
    const estimate::SummarizeOutcome out = estimate::run_summarize_stage(db, o);
    for (const std::string& w : out.warnings) spdlog::warn("{}", w);
    spdlog::info("{}", out.message);
    std::cout << estimate::format_summary_table(store::list_runs(db), out.summaries,
                                                out.calibrations);
    return 0;
  });
}
