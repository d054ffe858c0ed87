#include "pipeline/store/fits.h"

#include <cmath>
#include <nlohmann/json.hpp>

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
  Statement info = db.prepare(
      "INSERT INTO fit_info (model, created_at, stage_run_id, params_json, covariance_json, "
      "solver_report, converged, n_samples, cd_theory, reynolds) VALUES (?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?)");
  info.bind_all(f.model, utc_now_iso8601(), f.stage_run_id, f.params_json, cov.dump(),
                f.solver_report, f.converged ? 1 : 0, f.n_samples, f.cd_theory, f.reynolds);
  info.run();
  const std::int64_t id = db.last_insert_rowid();

  Statement row = db.prepare(
      "INSERT INTO fit (fit_id, model, param, value, sigma, cost, residual_rms_rad) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const FitParam& p : f.params) {
    row.bind_all(id, f.model, p.param, p.value);
    if (p.sigma && std::isfinite(*p.sigma))
      row.bind(5, *p.sigma);
    else
      row.bind_null(5);
    row.bind(6, f.cost).bind(7, f.residual_rms_rad);
    row.run();
  }
  Statement run = db.prepare(
      "INSERT INTO fit_run (fit_id, run_id, t_start_s, t_end_s, n_samples, rms_rad, params_json) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  for (const FitRunRecord& r : f.runs) {
    run.bind_all(id, r.run_id, r.t_start_s, r.t_end_s, r.n_samples, r.rms_rad,
                 params_to_json(r.params).dump());
    run.run();
  }
  return id;
}

std::optional<FitRecord> get_fit(const Database& db, std::int64_t fit_id) {
  Statement info = db.prepare(
      "SELECT model, created_at, stage_run_id, params_json, covariance_json, solver_report, "
      "converged, n_samples, cd_theory, reynolds FROM fit_info WHERE fit_id = ?");
  info.bind_all(fit_id);
  if (!info.step()) return std::nullopt;
  FitRecord f;
  f.fit_id = fit_id;
  f.model = info.column_text(0);
  f.created_at = info.column_text(1);
  if (!info.is_null(2)) f.stage_run_id = info.column_int(2);
  f.params_json = info.column_text(3);
  const nlohmann::json cov = nlohmann::json::parse(info.column_text(4));
  f.covariance_params = cov.at("params").get<std::vector<std::string>>();
  for (const auto& r : cov.at("matrix")) {
    std::vector<double> row;
    for (const auto& v : r) row.push_back(v.is_null() ? NAN : v.get<double>());
    f.covariance.push_back(row);
  }
  f.solver_report = info.column_text(5);
  f.converged = info.column_int(6) != 0;
  f.n_samples = info.column_int(7);
  f.cd_theory = info.column_optional_double(8);
  f.reynolds = info.column_optional_double(9);

  Statement rows = db.prepare(
      "SELECT param, value, sigma, cost, residual_rms_rad FROM fit WHERE fit_id = ? ORDER BY "
      "rowid");
  rows.bind_all(fit_id);
  while (rows.step()) {
    f.params.push_back(
        {rows.column_text(0), rows.column_double(1), rows.column_optional_double(2)});
    f.cost = rows.column_double(3);
    f.residual_rms_rad = rows.column_double(4);
  }
  Statement runs = db.prepare(
      "SELECT run_id, t_start_s, t_end_s, n_samples, rms_rad, params_json FROM fit_run "
      "WHERE fit_id = ? ORDER BY rowid");
  runs.bind_all(fit_id);
  while (runs.step()) {
    FitRunRecord r;
    r.run_id = runs.column_text(0);
    r.t_start_s = runs.column_double(1);
    r.t_end_s = runs.column_double(2);
    r.n_samples = runs.column_int(3);
    r.rms_rad = runs.column_double(4);
    r.params = params_from_json(runs.column_text(5));
    f.runs.push_back(std::move(r));
  }
  return f;
}

std::optional<FitRecord> latest_fit(const Database& db, const std::string& model) {
  Statement st = db.prepare("SELECT MAX(fit_id) FROM fit_info WHERE model = ?");
  st.bind_all(model);
  if (!st.step() || st.is_null(0)) return std::nullopt;
  return get_fit(db, st.column_int(0));
}

}  // namespace windbob::store
