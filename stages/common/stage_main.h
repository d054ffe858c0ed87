#pragma once
// What the mains of the stage executables share, so that every stage takes
// the same options, reports an error the same way and exits with the same
// statuses (docs/architecture.md, "Stage executables"):
//   --store STORE   the campaign's SQLite store (required)
//   --run ID        only this run; repeatable (default: every run)
//   --force         redo the work even when the stored result is fresh
//   -v, --verbose   debug messages in the log
// Logs go to standard error; results (tables) to standard output.

#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/store/database.h"
#include "stages/common/command_line.h"
#include "stages/common/each_run.h"
#include "stages/common/store_lock.h"

namespace windbob::stages {

struct StageCli {
  std::string store_path;
  std::vector<std::string> run_ids;  // empty: every run
  bool force = false;
  bool verbose = false;
};

// --store, --run (with `run_help`), --force (with `force_help`) and -v.
inline void add_stage_options(
    CLI::App& app, StageCli& cli, const std::string& force_help,
    const std::string& run_help = "only this run (repeatable; default: every run)") {
  app.add_option("--store", cli.store_path, "the campaign's SQLite store")->required();
  app.add_option("--run", cli.run_ids, run_help);
  app.add_flag("--force", cli.force, force_help);
  add_verbose_option(app, cli.verbose);
}

// Whether a stage writes the store (and so takes its writer lock first).
enum class StoreAccess { kWrite, kRead };

// body(db) on the opened store, its exit status; under the store's writer lock
// unless kRead. A store that cannot be locked or opened is kExitUsage (nothing
// was done), an error from the work kExitFailed; both reported as
// "PROGRAM: error: WHAT".
template <class Body>
int run_on_store(const StageCli& cli, std::string_view program, Body&& body,
                 StoreAccess access = StoreAccess::kWrite) {
  bool opened = false;
  try {
    const std::optional<store::StoreLock> lock =  // one writer per store
        access == StoreAccess::kWrite ? lock_store(cli.store_path) : std::nullopt;
    const store::Database db = store::Database::open_existing(cli.store_path);
    opened = true;
    return body(db);
  } catch (const std::exception& e) {
    report_error(program, e.what());
    return opened ? kExitFailed : kExitUsage;
  }
}

// The main of a per-run stage (decode, track, kinematics): the common options
// (with `force_help`), then the stage's own (add_own()); runs run_one(db, id)
// on each run asked for, or every run (for_each_run, which logs each run's
// outcome and goes on after a failed run).
template <class AddOwn, class RunOne>
int per_run_stage_main(int argc, char** argv, CLI::App& app, StageCli& cli,
                       const std::string& force_help, AddOwn&& add_own, RunOne&& run_one) {
  add_stage_options(app, cli, force_help);
  add_own();
  if (const auto status = parse_command_line(app, argc, argv, cli.verbose)) return *status;
  return run_on_store(cli, app.get_name(), [&](const store::Database& db) {
    return for_each_run(db, cli.run_ids, app.get_name(),
                        [&](const std::string& id) { return run_one(db, id); });
  });
}

}  // namespace windbob::stages
