#pragma once
// windbob-summarize: per wind run and method, mean and std of the wind over the
// run's last `window_s` seconds (frames flagged as outliers left out, n counts
// the rest) beside the anemometer's over the same window;
// then per method the throttle → wind calibration line. The whole campaign is
// recomputed and written in one transaction with its stage_run row.

#include <string>
#include <vector>

#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"

namespace windbob::estimate {

struct SummarizeOptions {
  double window_s = 10;
  bool force = false;
};

struct SummarizeOutcome {
  bool skipped = false;
  std::vector<store::SummaryRecord> summaries;
  std::vector<store::CalibrationRecord> calibrations;
  std::vector<std::string> warnings;  // e.g. a run too short for the window
  std::string message;
};

// Throws windbob::InputError for a bad anemometer log (nothing is written).
SummarizeOutcome run_summarize_stage(const store::Database& db, const SummarizeOptions& options);

// The per-throttle table a user reads at the end: one line per wind run, a
// column per method (mean ± std), then the anemometer; and the calibration lines.
std::string format_summary_table(const std::vector<store::RunRecord>& runs,
                                 const std::vector<store::SummaryRecord>& summaries,
                                 const std::vector<store::CalibrationRecord>& calibrations);

}  // namespace windbob::estimate
