#pragma once
// Typed access to model fits (schema 003): write one fit in a call, read a fit
// and the newest fit of a model.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct FitParam {
  std::string param;
  double value = 0;
  std::optional<double> sigma;
};

struct FitRunRecord {
  std::string run_id;
  double t_start_s = 0, t_end_s = 0;
  std::int64_t n_samples = 0;
  double rms_rad = 0;
  std::vector<FitParam> params;  // nuisance terms of the run
};

struct FitRecord {
  std::int64_t fit_id = 0;  // set by insert_fit
  std::string model;        // 'base', or 'base+added_mass', …
  std::string created_at;   // set by insert_fit
  std::optional<std::int64_t> stage_run_id;
  std::vector<FitParam> params;  // global parameters: the rows of `fit`
  double cost = 0;
  double residual_rms_rad = 0;
  std::string params_json;                      // full model parameters (model::params_to_json)
  std::vector<std::string> covariance_params;   // names, e.g. "cd", "wind_m_s@t40"
  std::vector<std::vector<double>> covariance;  // NaN entries stored as null
  std::string solver_report;
  bool converged = false;
  std::int64_t n_samples = 0;
  std::optional<double> cd_theory, reynolds;
  std::vector<FitRunRecord> runs;

  const FitParam* find(const std::string& param) const;
};

// Inserts the fit and its companions; returns the new fit_id. Call inside the
// stage's transaction.
std::int64_t insert_fit(const Database& db, const FitRecord& fit);
std::optional<FitRecord> get_fit(const Database& db, std::int64_t fit_id);
// The newest fit of `model` (largest fit_id), or nullopt when none.
std::optional<FitRecord> latest_fit(const Database& db, const std::string& model = "base");

}  // namespace windbob::store
