#pragma once
// What the mains of the stage executables share: the options every stage on a
// store takes, the store's writer lock and the store opened, and an error
// turned into exit status 1 with its message.

#include <exception>
#include <iostream>
#include <string>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "pipeline/store/database.h"
#include "stages/common/each_run.h"
#include "stages/common/store_lock.h"

namespace windbob::stages {

// --store STORE, required.
inline void add_store_option(CLI::App& app, std::string& store_path) {
  app.add_option("--store", store_path, "the campaign's SQLite store")->required();
}

// body(db) under the store's writer lock, its exit status; on an error,
// report(what) and 1.
template <class Body, class Report>
int with_store(const std::string& store_path, Body&& body, Report&& report) {
  try {
    const auto lock = lock_store(store_path);  // one writer per store
    const store::Database db = store::Database::open_existing(store_path);
    return body(db);
  } catch (const std::exception& e) {
    report(e.what());
    return 1;
  }
}

// with_store for a campaign stage: an error is printed as "PROGRAM: error: WHAT".
template <class Body>
int run_on_store(const std::string& store_path, const std::string& program, Body&& body) {
  return with_store(store_path, body,
                    [&](const char* what) { std::cerr << program << ": error: " << what << '\n'; });
}

// The main of a per-run stage (decode, track): --store, --run ID and --force
// (with `force_help`), then the stage's own options (add_own()); parses them
// and runs run_one(db, id) on the run or on every run (for_each_run, which logs
// each run's outcome). An error outside the runs is logged.
template <class AddOwn, class RunOne>
int per_run_stage_main(int argc, char** argv, CLI::App& app, const std::string& stage, bool& force,
                       const std::string& force_help, AddOwn&& add_own, RunOne&& run_one) {
  std::string store_path, run_id;
  add_store_option(app, store_path);
  app.add_option("--run", run_id, "only this run (default: every run in the store)");
  app.add_flag("--force", force, force_help);
  add_own();
  CLI11_PARSE(app, argc, argv);
  return with_store(
      store_path,
      [&](const store::Database& db) {
        return for_each_run(db, run_id, stage,
                            [&](const std::string& id) { return run_one(db, id); });
      },
      [](const char* what) { spdlog::error("{}", what); });
}

}  // namespace windbob::stages
