#pragma once
// Bookkeeping of stage executions (table stage_run): what ran, with which
// parameters and code, how it ended. A stage is fresh, and skipped, when its
// newest successful run has the same parameter hash and code version — the
// parameter hash covers the stage's inputs (e.g. the upstream stage's newest
// stage_run_id), so an upstream rerun makes it stale, like make.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct StageRun {
  std::int64_t stage_run_id = 0;
  std::string stage;
  std::optional<std::string> run_id;  // empty for campaign-wide stages
  std::string params_hash;
  std::string code_version;
  std::string started_at;
  std::optional<std::string> finished_at;
  std::string status;  // running | ok | failed | skipped
  std::optional<std::string> message;
  std::optional<double> frames_per_s;
};

// Records the start (status 'running'); commits on its own so an interrupted
// stage stays visible.
std::int64_t begin_stage_run(const Database& db, const std::string& stage,
                             const std::optional<std::string>& run_id,
                             const std::string& params_hash, const std::string& code_version);

// Marks it ok/failed/skipped. Call inside the stage's result transaction for
// 'ok', so results and their bookkeeping commit together.
void finish_stage_run(const Database& db, std::int64_t stage_run_id, const std::string& status,
                      const std::string& message = "",
                      std::optional<double> frames_per_s = std::nullopt);

// The newest run of a stage for a run (or campaign-wide when run_id is empty)
// with status 'ok'.
std::optional<StageRun> latest_ok_stage_run(const Database& db, const std::string& stage,
                                            const std::optional<std::string>& run_id);

// True when latest_ok_stage_run matches both the hash and the code version.
bool stage_is_fresh(const Database& db, const std::string& stage,
                    const std::optional<std::string>& run_id, const std::string& params_hash,
                    const std::string& code_version);

// Every stage run, oldest first (for the report's timing table).
std::vector<StageRun> list_stage_runs(const Database& db);

}  // namespace windbob::store
