#pragma once
// The body of a per-run stage executable (`windbob-<stage> --store S [--run ID]...`):
// the given runs, or every run of the store, one after another; a run that
// fails is logged and the others still run. Returns the exit status (0: all
// succeeded, 1: one failed).

#include <exception>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "pipeline/store/database.h"
#include "pipeline/store/runs.h"

namespace windbob::stages {

// run_one(run_id) runs the stage on one run and returns its summary message.
template <class RunOne>
int for_each_run(const store::Database& db, const std::vector<std::string>& run_ids,
                 const std::string& stage, RunOne&& run_one) {
  std::vector<std::string> ids = run_ids;
  if (ids.empty())
    for (const auto& r : store::list_runs(db)) ids.push_back(r.run_id);
  if (ids.empty()) spdlog::warn("{}: no runs in the store", db.path());
  int failed = 0;
  for (const auto& id : ids) {
    try {
      spdlog::info("{} {}: {}", stage, id, run_one(id));
    } catch (const std::exception& e) {
      ++failed;
      spdlog::error("{} {}: {}", stage, id, e.what());
    }
  }
  return failed ? 1 : 0;
}

}  // namespace windbob::stages
