#pragma once
// Typed access to wind estimation (schemas 004 and 007): estimates per run,
// model, method and frame; anemometer readings; per-run summaries and the
// campaign's calibration lines. Every row names its model: kBaseModel, or the
// diagnosed model's name ("base + wind_shear"). (Estimation reads its angles
// through kinematics.h.)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

inline constexpr const char* kBaseModel = "base";

// ---- estimates ----
struct EstimateRow {
  std::int64_t frame = 0;
  double t_s = 0;
  std::optional<double> wind_m_s, sigma_m_s, residual;
  bool outlier = false;
  // Schema 012, 3-D methods only: the wind's direction from x towards y and its 1σ.
  std::optional<double> wind_dir_deg, dir_sigma_deg;
};

struct EstimateInfo {
  std::string run_id, method;
  std::optional<std::int64_t> stage_run_id, fit_id;
  std::string params_json, options_json;
  std::int64_t n_frames = 0, n_estimates = 0, n_outliers = 0;
  std::string model = kBaseModel;
};

// Replaces one run's series of one model and method, and its info (call inside
// the stage's transaction).
void replace_estimates(const Database& db, const EstimateInfo& info,
                       const std::vector<EstimateRow>& rows);
std::vector<EstimateRow> get_estimates(const Database& db, const std::string& run_id,
                                       const std::string& method,
                                       const std::string& model = kBaseModel);
std::optional<EstimateInfo> get_estimate_info(const Database& db, const std::string& run_id,
                                              const std::string& method,
                                              const std::string& model = kBaseModel);
// Methods with estimates for a run, in the order equilibrium, dynamic, ekf,
// ekf_smoothed, equilibrium_3d, ekf_3d, ekf_3d_smoothed.
std::vector<std::string> estimate_methods(const Database& db, const std::string& run_id,
                                          const std::string& model = kBaseModel);
// The models with estimates or summaries: kBaseModel first, then the others by name.
std::vector<std::string> estimate_models(const Database& db);
// The diagnosed model with estimates (there is at most one: a new diagnosis
// replaces it), or "" when there is none.
std::string diagnosed_estimate_model(const Database& db);
// Removes every estimate, summary and calibration row of every model but the
// base one (a new diagnosis replaces the diagnosed model's rows).
void delete_non_base_estimates(const Database& db);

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
  // Standard uncertainty of mean_m_s: from the estimates' scatter, from the
  // fitted model's parameters, from the angle, and the three in quadrature.
  std::optional<double> u_scatter_m_s, u_model_m_s, u_angle_m_s, u_m_s;
  std::string model = kBaseModel;
  // Schema 009: when the wind had settled (the window starts no earlier), the
  // fraction of the window's frames with an angle, and whether the window is
  // shorter than window_s (the settled part of the run is).
  std::optional<double> settle_s, coverage;
  bool window_short = false;
  // Schema 012, 3-D methods only: the window's mean direction and its std.
  std::optional<double> dir_mean_deg, dir_std_deg;
  // Schema 013: what the row rests on (docs/quality.md). Frames of the window
  // the file has damaged; the run's EKF mean NIS with the 95 % band of a
  // consistent filter (EKF rows); the share of the window's dynamic estimates
  // flagged as outliers (dynamic rows); the reasons it is suspect, empty: none.
  std::int64_t corrupt_frames = 0;
  std::optional<double> ekf_mean_nis, ekf_nis_low, ekf_nis_high, outlier_share;
  std::vector<std::string> suspect;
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
  std::string model = kBaseModel;
};

// Replace every summary and calibration row of one model (its stage recomputes
// the whole campaign in one transaction); the records' own model is ignored.
void replace_summaries(const Database& db, const std::vector<SummaryRecord>& summaries,
                       const std::vector<CalibrationRecord>& calibrations,
                       const std::string& model = kBaseModel);
// One model's rows: by throttle (through run), then method order as in estimate_methods.
std::vector<SummaryRecord> list_summaries(const Database& db,
                                          const std::string& model = kBaseModel);
std::vector<CalibrationRecord> list_calibrations(const Database& db,
                                                 const std::string& model = kBaseModel);

}  // namespace windbob::store
