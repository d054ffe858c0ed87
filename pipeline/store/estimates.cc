#include "pipeline/store/estimates.h"

#include <algorithm>

#include "pipeline/store/table_rows.h"

namespace windbob::store {
namespace {
// Method order everywhere: the paper's order, then the smoother.
constexpr const char* kMethodOrder =
    "CASE method WHEN 'equilibrium' THEN 0 WHEN 'dynamic' THEN 1 WHEN 'ekf' THEN 2 "
    "WHEN 'ekf_smoothed' THEN 3 WHEN 'equilibrium_3d' THEN 4 WHEN 'ekf_3d' THEN 5 "
    "WHEN 'ekf_3d_smoothed' THEN 6 ELSE 7 END";

// The columns of estimate and estimate_info after run_id, model and method.
constexpr const char* kEstimateColumns =
    "frame, t_s, wind_m_s, sigma_m_s, residual, outlier, wind_dir_deg, dir_sigma_deg";
constexpr const char* kEstimateInfoColumns =
    "stage_run_id, fit_id, params_json, options_json, n_frames, n_estimates, n_outliers";
// The columns of summary after run_id, model and method; of calibration after model.
constexpr const char* kSummaryColumns =
    "window_s, t_begin_s, t_end_s, mean_m_s, std_m_s, n, anemometer_mean_m_s, anemometer_std_m_s, "
    "anemometer_n, u_scatter_m_s, u_model_m_s, u_angle_m_s, u_m_s, settle_s, coverage, "
    "window_short, dir_mean_deg, dir_std_deg, corrupt_frames, ekf_mean_nis, ekf_nis_low, "
    "ekf_nis_high, outlier_share, suspect";
constexpr const char* kCalibrationColumns =
    "method, window_s, n_runs, slope_m_s_per_pct, slope_sigma_m_s_per_pct, intercept_m_s, "
    "intercept_sigma_m_s, slope_intercept_correlation, residual_rms_m_s";

// Prepares "SELECT columns FROM table WHERE run_id = ? AND model = ? AND method = ? order_by",
// bound.
Statement select_series_rows(const Database& db, const std::string& table,
                             const std::string& columns, const std::string& run_id,
                             const std::string& model, const std::string& method,
                             const std::string& order_by = "") {
  return db.query("SELECT " + columns + " FROM " + table +
                      " WHERE run_id = ? AND model = ? AND method = ? " + order_by,
                  run_id, model, method);
}

}  // namespace

void replace_estimates(const Database& db, const EstimateInfo& info,
                       const std::vector<EstimateRow>& rows) {
  db.run("DELETE FROM estimate WHERE run_id = ? AND model = ? AND method = ?", info.run_id,
         info.model, info.method);
  Statement ins =
      prepare_insert(db, "estimate", std::string("run_id, model, method, ") + kEstimateColumns);
  for (const EstimateRow& r : rows)
    ins.bind_all(info.run_id, info.model, info.method, r.frame, r.t_s, r.wind_m_s, r.sigma_m_s,
                 r.residual, r.outlier ? 1 : 0, r.wind_dir_deg, r.dir_sigma_deg)
        .run();
  insert_or_replace_row(db, "estimate_info",
                        std::string("run_id, model, method, ") + kEstimateInfoColumns, info.run_id,
                        info.model, info.method, info.stage_run_id, info.fit_id, info.params_json,
                        info.options_json, info.n_frames, info.n_estimates, info.n_outliers);
}

std::vector<EstimateRow> get_estimates(const Database& db, const std::string& run_id,
                                       const std::string& method, const std::string& model) {
  Statement st =
      select_series_rows(db, "estimate", kEstimateColumns, run_id, model, method, "ORDER BY frame");
  return st.all_rows<EstimateRow>([&](EstimateRow& r) {
    st.read_all(r.frame, r.t_s, r.wind_m_s, r.sigma_m_s, r.residual, r.outlier, r.wind_dir_deg,
                r.dir_sigma_deg);
  });
}

std::optional<EstimateInfo> get_estimate_info(const Database& db, const std::string& run_id,
                                              const std::string& method, const std::string& model) {
  Statement st =
      select_series_rows(db, "estimate_info", kEstimateInfoColumns, run_id, model, method);
  return st.next_row<EstimateInfo>([&](EstimateInfo& i) {
    i.run_id = run_id;
    i.method = method;
    i.model = model;
    st.read_all(i.stage_run_id, i.fit_id, i.params_json, i.options_json, i.n_frames, i.n_estimates,
                i.n_outliers);
  });
}

std::vector<std::string> estimate_methods(const Database& db, const std::string& run_id,
                                          const std::string& model) {
  Statement st =
      db.query(std::string(
                   "SELECT method FROM estimate_info WHERE run_id = ? AND model = ? ORDER BY ") +
                   kMethodOrder,
               run_id, model);
  return st.all_rows<std::string>([&](std::string& method) { st.read_all(method); });
}

std::vector<std::string> estimate_models(const Database& db) {
  Statement st = db.prepare(
      "SELECT model FROM (SELECT model FROM estimate_info UNION SELECT model FROM summary) "
      "ORDER BY model <> 'base', model");
  return st.all_rows<std::string>([&](std::string& model) { st.read_all(model); });
}

std::string diagnosed_estimate_model(const Database& db) {
  for (const std::string& m : estimate_models(db))
    if (m != kBaseModel) return m;
  return "";
}

void delete_non_base_estimates(const Database& db) {
  for (const char* table : {"estimate", "estimate_info", "summary", "calibration"})
    db.exec(std::string("DELETE FROM ") + table + " WHERE model <> 'base'");
}

void replace_anemometer(const Database& db, const std::string& run_id,
                        const AnemometerSource& source,
                        const std::vector<AnemometerReading>& readings) {
  delete_run_rows(db, "anemometer", run_id);
  insert_or_replace_row(db, "anemometer_source", "run_id, log_path, unit, clock_time, n", run_id,
                        source.log_path, source.unit, source.clock_time ? 1 : 0,
                        static_cast<std::int64_t>(readings.size()));
  Statement ins = prepare_insert(db, "anemometer", "run_id, idx, t_s, speed_m_s");
  for (std::size_t i = 0; i < readings.size(); ++i)
    ins.bind_all(run_id, static_cast<std::int64_t>(i), readings[i].t_s, readings[i].speed_m_s)
        .run();
}

std::vector<AnemometerReading> get_anemometer(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "anemometer", "t_s, speed_m_s", run_id, "ORDER BY idx");
  return st.all_rows<AnemometerReading>(
      [&](AnemometerReading& a) { st.read_all(a.t_s, a.speed_m_s); });
}

void replace_summaries(const Database& db, const std::vector<SummaryRecord>& summaries,
                       const std::vector<CalibrationRecord>& calibrations,
                       const std::string& model) {
  for (const char* table : {"summary", "calibration"})
    db.run(std::string("DELETE FROM ") + table + " WHERE model = ?", model);
  Statement s =
      prepare_insert(db, "summary", std::string("run_id, model, method, ") + kSummaryColumns);
  for (const SummaryRecord& r : summaries) {
    std::optional<std::string> suspect;
    for (const std::string& why : r.suspect) suspect = suspect ? *suspect + "; " + why : why;
    s.bind_all(r.run_id, model, r.method, r.window_s, r.t_begin_s, r.t_end_s, r.mean_m_s, r.std_m_s,
               r.n, r.anemometer_mean_m_s, r.anemometer_std_m_s, r.anemometer_n, r.u_scatter_m_s,
               r.u_model_m_s, r.u_angle_m_s, r.u_m_s, r.settle_s, r.coverage,
               static_cast<std::int64_t>(r.window_short ? 1 : 0), r.dir_mean_deg, r.dir_std_deg,
               r.corrupt_frames, r.ekf_mean_nis, r.ekf_nis_low, r.ekf_nis_high, r.outlier_share,
               suspect)
        .run();
  }
  Statement c = prepare_insert(db, "calibration", std::string("model, ") + kCalibrationColumns);
  for (const CalibrationRecord& r : calibrations)
    c.bind_all(model, r.method, r.window_s, r.n_runs, r.slope_m_s_per_pct,
               r.slope_sigma_m_s_per_pct, r.intercept_m_s, r.intercept_sigma_m_s,
               r.slope_intercept_correlation, r.residual_rms_m_s)
        .run();
}

std::vector<SummaryRecord> list_summaries(const Database& db, const std::string& model) {
  // Unqualified columns are summary's: run has none of those names.
  Statement st = db.query(std::string("SELECT s.run_id, s.method, ") + kSummaryColumns +
                              " FROM summary s JOIN run r USING (run_id) WHERE s.model = ? "
                              "ORDER BY r.throttle_pct, s.run_id, " +
                              kMethodOrder,
                          model);
  return st.all_rows<SummaryRecord>([&](SummaryRecord& r) {
    r.model = model;
    std::optional<std::string> suspect;  // the reasons, '; '-separated
    st.read_all(r.run_id, r.method, r.window_s, r.t_begin_s, r.t_end_s, r.mean_m_s, r.std_m_s, r.n,
                r.anemometer_mean_m_s, r.anemometer_std_m_s, r.anemometer_n, r.u_scatter_m_s,
                r.u_model_m_s, r.u_angle_m_s, r.u_m_s, r.settle_s, r.coverage, r.window_short,
                r.dir_mean_deg, r.dir_std_deg, r.corrupt_frames, r.ekf_mean_nis, r.ekf_nis_low,
                r.ekf_nis_high, r.outlier_share, suspect);
    if (!suspect) return;
    for (std::size_t b = 0; b <= suspect->size();) {
      const std::size_t e = std::min(suspect->find("; ", b), suspect->size());
      r.suspect.push_back(suspect->substr(b, e - b));
      b = e + 2;
    }
  });
}

std::vector<CalibrationRecord> list_calibrations(const Database& db, const std::string& model) {
  Statement st = db.query(std::string("SELECT ") + kCalibrationColumns +
                              " FROM calibration WHERE model = ? ORDER BY " + kMethodOrder,
                          model);
  return st.all_rows<CalibrationRecord>([&](CalibrationRecord& r) {
    r.model = model;
    st.read_all(r.method, r.window_s, r.n_runs, r.slope_m_s_per_pct, r.slope_sigma_m_s_per_pct,
                r.intercept_m_s, r.intercept_sigma_m_s, r.slope_intercept_correlation,
                r.residual_rms_m_s);
  });
}

}  // namespace windbob::store
