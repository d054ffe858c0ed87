// windbob-report: regenerates a campaign's report (figures, CSV exports,
// index.html) from its store, without touching the videos.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "reports/report.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Draw a campaign's report from its store: the paper's figures (PNG + SVG, each with its\n"
      "data file and gnuplot script), CSV exports of every table and an index.html that a\n"
      "browser opens offline. Figures whose data is not in the store yet are replaced by a\n"
      "note. Prints the path of index.html.",
      "windbob-report"};
  stages::StageCli cli;
  reports::ReportOptions options;
  std::string out_dir;
  // The report is rebuilt whole every time, so --force changes nothing.
  stages::add_stage_options(app, cli, "accepted for uniformity: the report is always rebuilt",
                            "run of the single-run figures 10, 11 and 13 (default: the wind run "
                            "nearest 40 % throttle); once");
  app.get_option("--run")->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  app.add_option("--out", out_dir,
                 "report folder (default: <store stem>_report beside the store); "
                 "replaced as a whole when the new report is complete");
  app.add_option("--window-s", options.summary_window_s,
                 "last seconds of each run averaged in the run table")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--gnuplot", options.gnuplot.executable, "gnuplot executable")
      ->capture_default_str();
  if (const auto status = stages::parse_command_line(app, argc, argv, cli.verbose)) return *status;
  options.out_dir = out_dir;
  if (!cli.run_ids.empty()) options.featured_run_id = cli.run_ids.front();

  return stages::run_on_store(
      cli, app.get_name(),
      [&](const store::Database& db) {
        const reports::ReportResult r = reports::run_report(db, options);
        for (const auto& n : r.notes) spdlog::info("not drawn: {}", n);
        spdlog::info(
            "{} figures drawn, {} replaced by notes, {} failed; {} tables exported; {:.1f} s",
            r.figures_drawn, r.figures_missing, r.figures_failed, r.tables_exported, r.elapsed_s);
        std::cout << r.index_html.string() << '\n';
        return r.figures_failed > 0 ? stages::kExitFailed : stages::kExitOk;
      },
      stages::StoreAccess::kRead);  // it writes files only
}
