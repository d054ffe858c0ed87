#pragma once
// windbob-summarize: per wind run and method, mean and std of the wind over the
// run's last `window_s` seconds (frames flagged as outliers left out, n counts
// the rest) beside the anemometer's over the same window;
// then per method the throttle → wind calibration line. The whole campaign is
// recomputed and written in one transaction with its stage_run row.

#include <map>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/summary_budget.h"
#include "pipeline/summary/model_uncertainty.h"

namespace windbob::estimate {

struct SummarizeOptions : StageOptions {
  double window_s = 10;
  std::vector<std::string> run_ids;  // empty: every wind run
};

// warnings: e.g. a run too short for the window.
struct SummarizeOutcome : StageResult {
  std::vector<store::SummaryRecord> summaries;
  std::vector<store::BudgetRow> budget;
  std::vector<store::CalibrationRecord> calibrations;
};

// One model's summaries beside the anemometer's readings per run, and its
// calibration lines (the anemometer's own line only with the base model). Each
// mean carries its standard uncertainty: the batch-mean scatter; the fitted
// parameters' covariance (times `covariance_scale`, e.g. N / N_eff when the
// fit's residuals are correlated) carried to the wind; and the angle, known as
// well as the fit reproduces the measured angles (its residual RMS), carried
// by dW/dθ (model_uncertainty.h). With a `jackknife` covariance of the same
// globals, the parameter part is the larger of the two. Reads the store;
// writes nothing.
// Each summary's u_m_s is its uncertainty budget in quadrature
// (uncertainty_budget.h: also the pivot, the string length and the frame
// rate), whose rows come in `budget`.
struct ModelSummaries {
  std::vector<store::SummaryRecord> summaries;
  std::vector<store::CalibrationRecord> calibrations;
  std::vector<std::string> warnings;
  std::vector<store::BudgetRow> budget;
};
ModelSummaries summarize_model(
    const store::Database& db, const std::vector<store::RunRecord>& runs,
    const std::map<std::string, std::vector<store::AnemometerReading>>& anemometer,
    const std::string& model, double window_s, double covariance_scale = 1.0,
    const ParameterCovariance* jackknife = nullptr,
    const std::map<std::string, double>* model_choice_m_s = nullptr);  // by run id

// Throws windbob::InputError for a bad anemometer log (nothing is written).
SummarizeOutcome run_summarize_stage(const store::Database& db, const SummarizeOptions& options);

// The per-throttle table a user reads at the end: one line per wind run, a
// column per method (mean ± std), then the anemometer; and the calibration lines.
std::string format_summary_table(const std::vector<store::RunRecord>& runs,
                                 const std::vector<store::SummaryRecord>& summaries,
                                 const std::vector<store::CalibrationRecord>& calibrations);

}  // namespace windbob::estimate
