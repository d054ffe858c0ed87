#pragma once
// The stages `windbob run` drives, in order: one table, one row per stage,
// each row naming the stage's own function (pipeline/core/stage_contract.h).
// A later stage joins the campaign with one row in driver_stages.cc.
//
// Per-run stages run for every run (that they apply to), runs in parallel; the
// per-run stages between two barriers run back to back for a run. A stage with
// after_all_runs waits until every run has finished the stages above it (the
// kinematics of one run needs every run's track: the camera geometry is shared).
// Campaign-wide stages (run_id empty) run once, after every stage above them.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/store/database.h"
#include "pipeline/store/runs.h"

namespace windbob::campaign {

struct StageContext {
  const store::Database& db;
  std::string run_id;  // empty for campaign-wide stages
  bool force = false;
  ProgressFn progress;  // never empty
};

enum class StageScope { kPerRun, kCampaign };

struct StageEntry {
  std::string name;  // as --force takes it: decode, track, kinematics, …
  StageScope scope = StageScope::kPerRun;
  bool after_all_runs = false;  // per-run stage behind a barrier
  // Per-run stages only: which runs it applies to (empty: all).
  std::function<bool(const store::RunRecord&)> applies;
  // Does the work (or finds it fresh); throws with a clear message on failure.
  std::function<StageResult(const StageContext&)> run;
};

// The campaign's stages, in pipeline order.
const std::vector<StageEntry>& driver_stages();
// The same with the stages that run only when asked (`windbob run --diagnose`):
// diagnose (the discrepancy workflow) after summarize, then reestimate (every
// wind run again with the diagnosed model), before report.
const std::vector<StageEntry>& driver_stages_with_diagnose();

}  // namespace windbob::campaign
