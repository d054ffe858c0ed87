#pragma once
// windbob-fit: identifies the drag coefficient (and any other global parameter
// asked for) from the free-swing run(s) of a store, optionally with the wind
// runs, and stores the fit (schema 003) with the theoretical C_d(Re) beside it.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/fit/trajectory_fit.h"
#include "pipeline/store/database.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"

namespace windbob::fit {

struct FitStageOptions : StageOptions {
  bool include_wind_runs = false;       // add wind runs (each with its own wind)
  std::vector<std::string> extra_free;  // more global parameters, by name (e.g. length_m)
  std::vector<std::string> run_ids;     // empty: every run of the chosen kinds
  double max_step_s = 1.0 / 150;
};

struct FitStageOutcome : StageResult {
  store::FitRecord fit;  // the stored (or, when skipped, the newest) fit
};

// The runs a fit uses, read from the store and cut to their fit windows. A wind
// run without a usable wind onset is left out with a line in `warnings`; `phi_rad`
// (when given) receives each run's out-of-plane angle at its samples (NaN where
// not measured).
std::vector<RunSamples> load_fit_runs(const store::Database& db, bool include_free,
                                      bool include_wind, const std::vector<std::string>& run_ids,
                                      std::vector<std::string>* warnings = nullptr,
                                      std::vector<std::vector<double>>* phi_rad = nullptr);

// Drag-power weighted sphere C_d(Re) along the fitted trajectories: the constant
// C_d that theory says would dissipate the same energy (and its Re).
std::pair<double, double> theoretical_cd(const FitResult& fit, const std::vector<RunSamples>& runs);

// A fit result as a store record (model name, rows of globals, per-run terms).
store::FitRecord fit_record(const FitResult& fit, const std::vector<RunSamples>& runs,
                            const std::string& model);

// The store's campaign, whose manifest the fitting stages start from; throws
// std::runtime_error (run windbob run first) when the store has none.
store::CampaignRecord stored_campaign(const store::Database& db);

// Runs the stage: reads the manifest and kinematics, fits, writes one fit and
// its stage_run row in one transaction. Throws windbob::InputError or
// std::runtime_error with a clear message (no free-swing run, no angles, …).
FitStageOutcome run_fit_stage(const store::Database& db, const FitStageOptions& options);

}  // namespace windbob::fit
