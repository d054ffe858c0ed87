#pragma once
// What every figure of a report needs to know: the store, the campaign and its
// runs, the model parameters the figures simulate with (and where they came
// from), and which runs stand for the paper's single-run figures.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/model/parameters.h"
#include "pipeline/store/database.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "reports/gnuplot_figure.h"

namespace windbob::reports {

// A report is rebuilt every time: it has no freshness, and force is unused.
struct ReportOptions : StageOptions {
  // Where index.html goes; empty: "<store stem>_report" beside the store.
  std::filesystem::path out_dir;
  // The run of the single-run figures (10, 11, 13); empty: the wind run whose
  // throttle is nearest 40 % (the paper's), else the first run with angles.
  std::string featured_run_id;
  double summary_window_s = 10;  // "last 10 s" of the per-throttle numbers
  GnuplotOptions gnuplot;
};

struct ReportContext {
  const store::Database* db = nullptr;
  ReportOptions options;
  std::optional<store::CampaignRecord> campaign;
  std::vector<store::RunRecord> runs;   // by kind, throttle, id
  model::ParamsD params;                // what the figures simulate with
  std::string params_source;            // e.g. "manifest apparatus; C_d = 0.45 (model default)"
  std::optional<store::FitRecord> fit;  // the newest 'base' fit, whose C_d the figures use
  std::optional<std::string> featured_run_id;
  std::optional<std::string> free_swing_run_id;

  const store::RunRecord* run(const std::string& run_id) const;
  std::vector<const store::RunRecord*> wind_runs() const;  // by throttle
  std::string campaign_name() const;
};

// Throws std::invalid_argument when options.featured_run_id names no run.
ReportContext load_context(const store::Database& db, const ReportOptions& options);

// The output folder ReportOptions::out_dir stands for.
std::filesystem::path report_dir(const store::Database& db, const ReportOptions& options);

}  // namespace windbob::reports
