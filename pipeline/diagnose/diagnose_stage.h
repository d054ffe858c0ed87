#pragma once
// windbob-diagnose: the discrepancy workflow over every run of a store, its
// result written whole (schema 005) with the base and final model fits (models
// 'diagnose_base' and 'diagnose_final' in the fit tables, for the before/after
// figure).

#include <string>
#include <vector>

#include "pipeline/diagnose/diagnose.h"
#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"

namespace windbob::diagnose {

struct DiagnoseStageOptions {
  std::vector<std::string> effects;  // candidates to try; empty: the whole library
  int max_steps = 4;
  int num_threads = 2;
  bool force = false;
};

struct DiagnoseStageOutcome {
  bool skipped = false;
  store::DiagnosisRecord record;
  std::vector<std::string> warnings;  // runs left out, and why
};

// The rows and metrics of a diagnosis as the store keeps them.
store::DiagnosisRecord diagnosis_record(const Diagnosis& d);

DiagnoseStageOutcome run_diagnose_stage(const store::Database& db,
                                        const DiagnoseStageOptions& options);

}  // namespace windbob::diagnose
