// windbob: the campaign driver. `windbob run MANIFEST` runs every stage over
// every run of a campaign into one SQLite store, in parallel, skipping what is
// fresh; Ctrl-C stops cleanly, and a rerun picks up where it stopped.

#include <CLI/CLI.hpp>
#include <iostream>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <thread>

#include "pipeline/campaign/driver.h"
#include "pipeline/campaign/results_table.h"

int main(int argc, char** argv) {
  using namespace windbob;
  campaign::install_stop_signal_handlers();  // first: a Ctrl-C at any moment stops cleanly
  CLI::App app{"windbob: wind speed from videos of a ping-pong ball pendulum"};
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand(
      "run",
      "Run every stage over every run of a campaign manifest (decode, kinematics, fit, "
      "estimate, summarize, …) into its store. Fresh stages are skipped; exit status 0 only "
      "when every stage of every run succeeded.");
  std::string manifest;
  campaign::DriverOptions o;
  o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> force;
  bool plain = false;
  run->add_option("MANIFEST", manifest, "the campaign's manifest.json")->required();
  run->add_option("--store", o.store_path,
                  "the SQLite store (default: next to the manifest, named after the campaign)");
  run->add_option("--jobs,-j", o.jobs, "runs processed in parallel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::string names;
  for (const auto& s : campaign::driver_stages_with_diagnose()) names += " " + s.name;
  run->add_option("--force", force,
                  "redo a stage even when fresh (repeatable): all," + names);
  run->add_option("--until", o.until, "stop after this stage (e.g. kinematics)");
  run->add_flag("--plain", plain, "plain log lines even on a terminal");
  bool diagnose = false;
  run->add_flag("--diagnose", diagnose,
                "also run the discrepancy workflow (windbob-diagnose) and estimate every wind run "
                "again with the diagnosed model, before the report");
  CLI11_PARSE(app, argc, argv);

  spdlog::set_default_logger(spdlog::stderr_color_mt("windbob"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");
  o.force.insert(force.begin(), force.end());
  if (plain) o.progress = campaign::ProgressStyle::kLog;
  try {
    for (const char* s : {"diagnose", "reestimate"})
      diagnose = diagnose || o.until == s || o.force.count(s);
    const campaign::DriverResult r = campaign::run_campaign(
        manifest, o, diagnose ? campaign::driver_stages_with_diagnose() : campaign::driver_stages());
    int counts[4] = {0, 0, 0, 0};
    for (const auto& s : r.outcomes) ++counts[static_cast<int>(s.status)];
    spdlog::info("store {}: {} done, {} fresh, {} failed, {} not run{}", r.store_path, counts[0],
                 counts[1], counts[2], counts[3], r.interrupted ? " (interrupted)" : "");
    // The answer the user came for, on standard output (logs go to stderr), also
    // after a partial failure: the other runs' results stand.
    if (const std::string table = campaign::results_table(r.store_path); !table.empty())
      std::cout << '\n' << table << std::flush;
    if (!r.ok()) {
      std::cerr << "windbob run: " << (r.interrupted ? "interrupted; rerun to continue\n" : "")
                << (r.failed() ? "failed stages:\n" : "");
      for (const auto& s : r.outcomes)
        if (s.status == campaign::StageOutcome::Status::kFailed)
          std::cerr << "  " << s.stage << " " << (s.run_id.empty() ? "(campaign)" : s.run_id)
                    << ": " << s.message << '\n';
      return r.interrupted ? 130 : 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "windbob run: error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
