#pragma once
// The gap between the wind estimates and the handheld anemometer, per wind run,
// with the base model and with the diagnosed one side by side: what the user
// compares the morning after, and what a diagnosis should shrink.
//
// gap = estimate − anemometer over the same summary window. Its standard
// uncertainty combines the estimate's (summary u_m_s: scatter and fitted
// parameters) with the anemometer's scatter over the window (std / √n; the
// meter's own calibration is not known to windbob and not included). A gap is
// "left over" when it exceeds its expanded uncertainty U = k u, k = 2 (about
// 95 %, GUM).

#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"

namespace windbob::estimate {

inline constexpr double kGapCoverageFactor = 2;

struct GapRow {
  std::string run_id;
  std::optional<double> throttle_pct;
  double anemometer_m_s = 0, anemometer_u_m_s = 0;
  std::optional<double> base_m_s, base_u_m_s;            // estimate with the base model
  std::optional<double> diagnosed_m_s, diagnosed_u_m_s;  // … with the diagnosed model
  std::optional<double> gap_base_m_s, gap_diagnosed_m_s;
  std::optional<double> gap_base_u_m_s, gap_diagnosed_u_m_s;  // combined standard uncertainty
  // |gap| > k u with the diagnosed model (or with the base model when there is none).
  bool left_over = false;
};

struct GapStats {
  std::size_t n = 0;
  double mean_m_s = 0, rms_m_s = 0;
};

struct GapComparison {
  std::string method;
  std::string diagnosed_model;  // empty: no diagnosed estimates
  std::vector<GapRow> rows;     // wind runs with an anemometer reading in their window
  GapStats base, diagnosed;     // over the runs that have both
};

// One method's gaps; `diagnosed` may be empty (no diagnosis).
GapComparison compare_anemometer_gap(const std::vector<store::RunRecord>& runs,
                                     const std::vector<store::SummaryRecord>& base,
                                     const std::vector<store::SummaryRecord>& diagnosed,
                                     const std::string& diagnosed_model, const std::string& method);

// The user's tables: estimates base → diagnosed per run and method beside the
// anemometer, both models' calibration lines, the gap per run for `gap_method`,
// the gap's mean and RMS for every method, and what is left over.
std::string format_model_comparison(
    const std::vector<store::RunRecord>& runs, const std::vector<store::SummaryRecord>& base,
    const std::vector<store::CalibrationRecord>& base_calibrations,
    const std::vector<store::SummaryRecord>& diagnosed,
    const std::vector<store::CalibrationRecord>& diagnosed_calibrations,
    const std::string& diagnosed_model, const std::string& gap_method = "ekf");

}  // namespace windbob::estimate
