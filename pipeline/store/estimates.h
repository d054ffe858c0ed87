#pragma once
// Typed access to wind estimation (schema 004): estimates per run, method and
// frame; anemometer readings; per-run summaries and the campaign's calibration
// lines. (Estimation reads its angles through kinematics.h.)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

// ---- estimates ----
struct EstimateRow {
  std::int64_t frame = 0;
  double t_s = 0;
  std::optional<double> wind_m_s, sigma_m_s, residual;
  bool outlier = false;
};

struct EstimateInfo {
  std::string run_id, method;
  std::optional<std::int64_t> stage_run_id, fit_id;
  std::string params_json, options_json;
  std::int64_t n_frames = 0, n_estimates = 0, n_outliers = 0;
};

// Replaces one run's series of one method and its info (call inside the
// stage's transaction).
void replace_estimates(const Database& db, const EstimateInfo& info,
                       const std::vector<EstimateRow>& rows);
std::vector<EstimateRow> get_estimates(const Database& db, const std::string& run_id,
                                       const std::string& method);
std::optional<EstimateInfo> get_estimate_info(const Database& db, const std::string& run_id,
                                              const std::string& method);
// Methods with estimates for a run, in the order equilibrium, dynamic, ekf, ekf_smoothed.
std::vector<std::string> estimate_methods(const Database& db, const std::string& run_id);

// ---- anemometer ----
struct AnemometerSource {
  std::optional<std::string> log_path;  // absent: a single manifest reading
  std::string unit;
  bool clock_time = false;
};
struct AnemometerReading {
  std::optional<double> t_s;  // absent for a single reading
  double speed_m_s = 0;
};
void replace_anemometer(const Database& db, const std::string& run_id,
                        const AnemometerSource& source,
                        const std::vector<AnemometerReading>& readings);
std::vector<AnemometerReading> get_anemometer(const Database& db, const std::string& run_id);

// ---- summaries and calibration ----
struct SummaryRecord {
  std::string run_id, method;
  double window_s = 0, t_begin_s = 0, t_end_s = 0;
  std::optional<double> mean_m_s, std_m_s;
  std::int64_t n = 0;
  std::optional<double> anemometer_mean_m_s, anemometer_std_m_s;
  std::int64_t anemometer_n = 0;
};
struct CalibrationRecord {
  std::string method;
  double window_s = 0;
  std::int64_t n_runs = 0;
  double slope_m_s_per_pct = 0;
  std::optional<double> slope_sigma_m_s_per_pct;
  double intercept_m_s = 0;
  std::optional<double> intercept_sigma_m_s, slope_intercept_correlation;
  double residual_rms_m_s = 0;
};

// Replace every summary and calibration row (windbob-summarize recomputes the
// whole campaign in one transaction).
void replace_summaries(const Database& db, const std::vector<SummaryRecord>& summaries,
                       const std::vector<CalibrationRecord>& calibrations);
// By throttle (through run), then method order as in estimate_methods.
std::vector<SummaryRecord> list_summaries(const Database& db);
std::vector<CalibrationRecord> list_calibrations(const Database& db);

}  // namespace windbob::store
