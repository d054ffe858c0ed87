#include "pipeline/store/fits.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "pipeline/store/table_rows.h"

namespace windbob::store {

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json params_to_json(const std::vector<FitParam>& ps) {
  nlohmann::json j = nlohmann::json::object();
  for (const FitParam& p : ps)
    j[p.param] = {{"value", p.value},
                  {"sigma", p.sigma ? number_or_null(*p.sigma) : nlohmann::json()}};
  return j;
}

std::vector<FitParam> params_from_json(const std::string& text) {
  std::vector<FitParam> out;
  const nlohmann::json j = nlohmann::json::parse(text);
  for (const auto& [k, v] : j.items()) {
    FitParam p{k, v.at("value").get<double>(), std::nullopt};
    if (!v.at("sigma").is_null()) p.sigma = v.at("sigma").get<double>();
    out.push_back(p);
  }
  return out;
}

}  // namespace

const FitParam* FitRecord::find(const std::string& param) const {
  for (const FitParam& p : params)
    if (p.param == param) return &p;
  return nullptr;
}

std::int64_t insert_fit(const Database& db, const FitRecord& f) {
  nlohmann::json cov = {{"params", f.covariance_params}, {"matrix", nlohmann::json::array()}};
  for (const auto& row : f.covariance) {
    nlohmann::json r = nlohmann::json::array();
    for (double v : row) r.push_back(number_or_null(v));
    cov["matrix"].push_back(r);
  }
  insert_row(
      db, "fit_info",
      "model, created_at, stage_run_id, params_json, covariance_json, solver_report, converged, "
      "n_samples, cd_theory, reynolds",
      f.model, utc_now_iso8601(), f.stage_run_id, f.params_json, cov.dump(), f.solver_report,
      f.converged ? 1 : 0, f.n_samples, f.cd_theory, f.reynolds);
  const std::int64_t id = db.last_insert_rowid();

  Statement row =
      prepare_insert(db, "fit", "fit_id, model, param, value, sigma, cost, residual_rms_rad");
  for (const FitParam& p : f.params)
    row.bind_all(id, f.model, p.param, p.value, finite_or_null(p.sigma), f.cost, f.residual_rms_rad)
        .run();
  Statement run =
      prepare_insert(db, "fit_run",
                     "fit_id, run_id, t_start_s, t_end_s, n_samples, rms_rad, params_json");
  for (const FitRunRecord& r : f.runs)
    run.bind_all(id, r.run_id, r.t_start_s, r.t_end_s, r.n_samples, r.rms_rad,
                 params_to_json(r.params).dump())
        .run();
  return id;
}

std::optional<FitRecord> get_fit(const Database& db, std::int64_t fit_id) {
  Statement info = db.query(
      "SELECT model, created_at, stage_run_id, params_json, covariance_json, solver_report, "
      "converged, n_samples, cd_theory, reynolds FROM fit_info WHERE fit_id = ?",
      fit_id);
  std::optional<FitRecord> out = info.next_row<FitRecord>([&](FitRecord& f) {
    std::string covariance_json;
    info.read_all(f.model, f.created_at, f.stage_run_id, f.params_json, covariance_json,
                  f.solver_report, f.converged, f.n_samples, f.cd_theory, f.reynolds);
    const nlohmann::json cov = nlohmann::json::parse(covariance_json);
    f.covariance_params = cov.at("params").get<std::vector<std::string>>();
    for (const auto& r : cov.at("matrix")) {
      std::vector<double> row;
      for (const auto& v : r) row.push_back(v.is_null() ? NAN : v.get<double>());
      f.covariance.push_back(row);
    }
  });
  if (!out) return std::nullopt;
  FitRecord& f = *out;
  f.fit_id = fit_id;

  // Every row of `fit` repeats the fit's cost and residual.
  Statement rows = db.query(
      "SELECT param, value, sigma, cost, residual_rms_rad FROM fit WHERE fit_id = ? ORDER BY "
      "rowid",
      fit_id);
  f.params = rows.all_rows<FitParam>(
      [&](FitParam& p) { rows.read_all(p.param, p.value, p.sigma, f.cost, f.residual_rms_rad); });
  Statement runs = db.query(
      "SELECT run_id, t_start_s, t_end_s, n_samples, rms_rad, params_json FROM fit_run "
      "WHERE fit_id = ? ORDER BY rowid",
      fit_id);
  f.runs = runs.all_rows<FitRunRecord>([&](FitRunRecord& r) {
    std::string params_json;
    runs.read_all(r.run_id, r.t_start_s, r.t_end_s, r.n_samples, r.rms_rad, params_json);
    r.params = params_from_json(params_json);
  });
  return out;
}

std::optional<FitRecord> latest_fit(const Database& db, const std::string& model) {
  Statement st = db.query("SELECT MAX(fit_id) FROM fit_info WHERE model = ?", model);
  if (!st.step() || st.is_null(0)) return std::nullopt;
  return get_fit(db, st.column_int(0));
}

}  // namespace windbob::store
