#pragma once
// windbob-diagnose: the discrepancy workflow over every run of a store, its
// result written whole (schema 005) with the base and final model fits (models
// 'diagnose_base' and 'diagnose_final' in the fit tables, for the before/after
// figure).

#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/diagnose/diagnose.h"
#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"

namespace windbob::diagnose {

struct DiagnoseStageOptions : StageOptions {
  std::vector<std::string> effects;  // candidates to try; empty: the whole library
  std::vector<std::string> run_ids;  // the runs it uses; empty: every run
  int max_steps = 4;
  int num_threads = 2;
};

// message: the final model and what was named; warnings: runs left out, and why.
struct DiagnoseStageOutcome : StageResult {
  store::DiagnosisRecord record;
};

// The rows and metrics of a diagnosis as the store keeps them.
store::DiagnosisRecord diagnosis_record(const Diagnosis& d);

DiagnoseStageOutcome run_diagnose_stage(const store::Database& db,
                                        const DiagnoseStageOptions& options);

}  // namespace windbob::diagnose
