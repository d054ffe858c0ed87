#include "pipeline/store/estimates.h"

#include <algorithm>

namespace windbob::store {
namespace {
// Method order everywhere: the paper's order, then the smoother.
constexpr const char* kMethodOrder =
    "CASE method WHEN 'equilibrium' THEN 0 WHEN 'dynamic' THEN 1 WHEN 'ekf' THEN 2 "
    "WHEN 'ekf_smoothed' THEN 3 WHEN 'equilibrium_3d' THEN 4 WHEN 'ekf_3d' THEN 5 "
    "WHEN 'ekf_3d_smoothed' THEN 6 ELSE 7 END";
}  // namespace

void replace_estimates(const Database& db, const EstimateInfo& info,
                       const std::vector<EstimateRow>& rows) {
  Statement del = db.prepare("DELETE FROM estimate WHERE run_id = ? AND model = ? AND method = ?");
  del.bind_all(info.run_id, info.model, info.method);
  del.run();
  Statement ins = db.prepare(
      "INSERT INTO estimate (run_id, model, method, frame, t_s, wind_m_s, sigma_m_s, residual, "
      "outlier, wind_dir_deg, dir_sigma_deg) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const EstimateRow& r : rows) {
    ins.bind_all(info.run_id, info.model, info.method, r.frame, r.t_s, r.wind_m_s, r.sigma_m_s,
                 r.residual, r.outlier ? 1 : 0, r.wind_dir_deg, r.dir_sigma_deg);
    ins.run();
  }
  Statement put = db.prepare(
      "INSERT OR REPLACE INTO estimate_info (run_id, model, method, stage_run_id, fit_id, "
      "params_json, options_json, n_frames, n_estimates, n_outliers) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  put.bind_all(info.run_id, info.model, info.method, info.stage_run_id, info.fit_id,
               info.params_json, info.options_json, info.n_frames, info.n_estimates,
               info.n_outliers);
  put.run();
}

std::vector<EstimateRow> get_estimates(const Database& db, const std::string& run_id,
                                       const std::string& method, const std::string& model) {
  Statement st = db.prepare(
      "SELECT frame, t_s, wind_m_s, sigma_m_s, residual, outlier, wind_dir_deg, dir_sigma_deg "
      "FROM estimate WHERE run_id = ? AND model = ? AND method = ? ORDER BY frame");
  st.bind_all(run_id, model, method);
  std::vector<EstimateRow> out;
  while (st.step())
    out.push_back({st.column_int(0), st.column_double(1), st.column_optional_double(2),
                   st.column_optional_double(3), st.column_optional_double(4),
                   st.column_int(5) != 0, st.column_optional_double(6),
                   st.column_optional_double(7)});
  return out;
}

std::optional<EstimateInfo> get_estimate_info(const Database& db, const std::string& run_id,
                                              const std::string& method, const std::string& model) {
  Statement st = db.prepare(
      "SELECT stage_run_id, fit_id, params_json, options_json, n_frames, n_estimates, n_outliers "
      "FROM estimate_info WHERE run_id = ? AND model = ? AND method = ?");
  st.bind_all(run_id, model, method);
  if (!st.step()) return std::nullopt;
  EstimateInfo i;
  i.run_id = run_id;
  i.method = method;
  i.model = model;
  if (!st.is_null(0)) i.stage_run_id = st.column_int(0);
  if (!st.is_null(1)) i.fit_id = st.column_int(1);
  i.params_json = st.column_text(2);
  i.options_json = st.column_text(3);
  i.n_frames = st.column_int(4);
  i.n_estimates = st.column_int(5);
  i.n_outliers = st.column_int(6);
  return i;
}

std::vector<std::string> estimate_methods(const Database& db, const std::string& run_id,
                                          const std::string& model) {
  Statement st = db.prepare(
      std::string("SELECT method FROM estimate_info WHERE run_id = ? AND model = ? ORDER BY ") +
      kMethodOrder);
  st.bind_all(run_id, model);
  std::vector<std::string> out;
  while (st.step()) out.push_back(st.column_text(0));
  return out;
}

std::vector<std::string> estimate_models(const Database& db) {
  Statement st = db.prepare(
      "SELECT model FROM (SELECT model FROM estimate_info UNION SELECT model FROM summary) "
      "ORDER BY model <> 'base', model");
  std::vector<std::string> out;
  while (st.step()) out.push_back(st.column_text(0));
  return out;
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
  Statement del = db.prepare("DELETE FROM anemometer WHERE run_id = ?");
  del.bind_all(run_id);
  del.run();
  Statement src = db.prepare(
      "INSERT OR REPLACE INTO anemometer_source (run_id, log_path, unit, clock_time, n) "
      "VALUES (?, ?, ?, ?, ?)");
  src.bind_all(run_id, source.log_path, source.unit, source.clock_time ? 1 : 0,
               static_cast<std::int64_t>(readings.size()));
  src.run();
  Statement ins =
      db.prepare("INSERT INTO anemometer (run_id, idx, t_s, speed_m_s) VALUES (?, ?, ?, ?)");
  for (std::size_t i = 0; i < readings.size(); ++i) {
    ins.bind_all(run_id, static_cast<std::int64_t>(i), readings[i].t_s, readings[i].speed_m_s);
    ins.run();
  }
}

std::vector<AnemometerReading> get_anemometer(const Database& db, const std::string& run_id) {
  Statement st = db.prepare("SELECT t_s, speed_m_s FROM anemometer WHERE run_id = ? ORDER BY idx");
  st.bind_all(run_id);
  std::vector<AnemometerReading> out;
  while (st.step()) out.push_back({st.column_optional_double(0), st.column_double(1)});
  return out;
}

void replace_summaries(const Database& db, const std::vector<SummaryRecord>& summaries,
                       const std::vector<CalibrationRecord>& calibrations,
                       const std::string& model) {
  for (const char* table : {"summary", "calibration"}) {
    Statement del = db.prepare(std::string("DELETE FROM ") + table + " WHERE model = ?");
    del.bind_all(model);
    del.run();
  }
  Statement s = db.prepare(
      "INSERT INTO summary (run_id, model, method, window_s, t_begin_s, t_end_s, mean_m_s, "
      "std_m_s, n, anemometer_mean_m_s, anemometer_std_m_s, anemometer_n, u_scatter_m_s, "
      "u_model_m_s, u_angle_m_s, u_m_s, settle_s, coverage, window_short, dir_mean_deg, "
      "dir_std_deg, corrupt_frames, ekf_mean_nis, ekf_nis_low, ekf_nis_high, outlier_share, "
      "suspect) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?)");
  for (const SummaryRecord& r : summaries) {
    std::optional<std::string> suspect;
    for (const std::string& why : r.suspect) suspect = suspect ? *suspect + "; " + why : why;
    s.bind_all(r.run_id, model, r.method, r.window_s, r.t_begin_s, r.t_end_s, r.mean_m_s, r.std_m_s,
               r.n, r.anemometer_mean_m_s, r.anemometer_std_m_s, r.anemometer_n, r.u_scatter_m_s,
               r.u_model_m_s, r.u_angle_m_s, r.u_m_s, r.settle_s, r.coverage,
               static_cast<std::int64_t>(r.window_short ? 1 : 0), r.dir_mean_deg, r.dir_std_deg,
               r.corrupt_frames, r.ekf_mean_nis, r.ekf_nis_low, r.ekf_nis_high, r.outlier_share,
               suspect);
    s.run();
  }
  Statement c = db.prepare(
      "INSERT INTO calibration (model, method, window_s, n_runs, slope_m_s_per_pct, "
      "slope_sigma_m_s_per_pct, intercept_m_s, intercept_sigma_m_s, slope_intercept_correlation, "
      "residual_rms_m_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const CalibrationRecord& r : calibrations) {
    c.bind_all(model, r.method, r.window_s, r.n_runs, r.slope_m_s_per_pct,
               r.slope_sigma_m_s_per_pct, r.intercept_m_s, r.intercept_sigma_m_s,
               r.slope_intercept_correlation, r.residual_rms_m_s);
    c.run();
  }
}

std::vector<SummaryRecord> list_summaries(const Database& db, const std::string& model) {
  Statement st = db.prepare(
      std::string("SELECT s.run_id, s.method, s.window_s, s.t_begin_s, s.t_end_s, s.mean_m_s, "
                  "s.std_m_s, s.n, s.anemometer_mean_m_s, s.anemometer_std_m_s, s.anemometer_n, "
                  "s.u_scatter_m_s, s.u_model_m_s, s.u_angle_m_s, s.u_m_s, s.settle_s, s.coverage, "
                  "s.window_short, s.dir_mean_deg, s.dir_std_deg, s.corrupt_frames, "
                  "s.ekf_mean_nis, s.ekf_nis_low, s.ekf_nis_high, s.outlier_share, s.suspect "
                  "FROM summary s JOIN run r USING (run_id) WHERE s.model = ? "
                  "ORDER BY r.throttle_pct, s.run_id, ") +
      kMethodOrder);
  st.bind_all(model);
  std::vector<SummaryRecord> out;
  while (st.step()) {
    SummaryRecord r;
    r.model = model;
    r.run_id = st.column_text(0);
    r.method = st.column_text(1);
    r.window_s = st.column_double(2);
    r.t_begin_s = st.column_double(3);
    r.t_end_s = st.column_double(4);
    r.mean_m_s = st.column_optional_double(5);
    r.std_m_s = st.column_optional_double(6);
    r.n = st.column_int(7);
    r.anemometer_mean_m_s = st.column_optional_double(8);
    r.anemometer_std_m_s = st.column_optional_double(9);
    r.anemometer_n = st.column_int(10);
    r.u_scatter_m_s = st.column_optional_double(11);
    r.u_model_m_s = st.column_optional_double(12);
    r.u_angle_m_s = st.column_optional_double(13);
    r.u_m_s = st.column_optional_double(14);
    r.settle_s = st.column_optional_double(15);
    r.coverage = st.column_optional_double(16);
    r.window_short = st.column_int(17) != 0;
    r.dir_mean_deg = st.column_optional_double(18);
    r.dir_std_deg = st.column_optional_double(19);
    r.corrupt_frames = st.column_int(20);
    r.ekf_mean_nis = st.column_optional_double(21);
    r.ekf_nis_low = st.column_optional_double(22);
    r.ekf_nis_high = st.column_optional_double(23);
    r.outlier_share = st.column_optional_double(24);
    if (const auto why = st.column_optional_text(25)) {
      for (std::size_t b = 0; b <= why->size();) {
        const std::size_t e = std::min(why->find("; ", b), why->size());
        r.suspect.push_back(why->substr(b, e - b));
        b = e + 2;
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<CalibrationRecord> list_calibrations(const Database& db, const std::string& model) {
  Statement st = db.prepare(
      std::string("SELECT method, window_s, n_runs, slope_m_s_per_pct, slope_sigma_m_s_per_pct, "
                  "intercept_m_s, intercept_sigma_m_s, slope_intercept_correlation, "
                  "residual_rms_m_s FROM calibration WHERE model = ? ORDER BY ") +
      kMethodOrder);
  st.bind_all(model);
  std::vector<CalibrationRecord> out;
  while (st.step()) {
    CalibrationRecord r;
    r.model = model;
    r.method = st.column_text(0);
    r.window_s = st.column_double(1);
    r.n_runs = st.column_int(2);
    r.slope_m_s_per_pct = st.column_double(3);
    r.slope_sigma_m_s_per_pct = st.column_optional_double(4);
    r.intercept_m_s = st.column_double(5);
    r.intercept_sigma_m_s = st.column_optional_double(6);
    r.slope_intercept_correlation = st.column_optional_double(7);
    r.residual_rms_m_s = st.column_double(8);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace windbob::store
