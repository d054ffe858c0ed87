#include "pipeline/fit/fit_stage.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include <fmt/format.h>

#include "pipeline/config/apparatus.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/core/units.h"
#include "pipeline/fit/fit_window.h"
#include "pipeline/model/derived.h"
#include "pipeline/model/params_json.h"
#include "pipeline/model/simulator.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::fit {

namespace {
constexpr const char* kStage = "fit";

bool wanted(const std::vector<std::string>& ids, const std::string& id) {
  if (ids.empty()) return true;
  for (const auto& s : ids)
    if (s == id) return true;
  return false;
}
}  // namespace

std::vector<RunSamples> load_fit_runs(const store::Database& db, bool include_free,
                                      bool include_wind, const std::vector<std::string>& run_ids,
                                      std::vector<std::string>* warnings,
                                      std::vector<std::vector<double>>* phi_rad) {
  std::vector<RunSamples> out;
  for (const store::RunRecord& run : store::list_runs(db)) {
    const bool wind = run.kind == "wind";
    if ((wind && !include_wind) || (!wind && !include_free) || !wanted(run_ids, run.run_id))
      continue;
    std::vector<store::KinematicsRow> angles;
    for (const auto& k : store::get_kinematics(db, run.run_id))
      if (k.theta_rad) angles.push_back(k);  // frames without a ball are left out
    if (angles.size() < 10)
      throw std::runtime_error(db.path() + ": run " + run.run_id + " has " +
                               std::to_string(angles.size()) +
                               " measured angles; run windbob-kinematics first");
    std::vector<double> t, th, ph;
    for (const auto& a : angles) {
      if (!t.empty() && !(a.t_s > t.back())) continue;  // duplicate timestamps
      t.push_back(a.t_s);
      th.push_back(*a.theta_rad);
      ph.push_back(a.phi_rad ? *a.phi_rad : NAN);
    }
    size_t start = 0;
    try {
      start = wind ? wind_window_start_index(t, th) : motion_start_index(t, th);
    } catch (const std::invalid_argument& e) {
      if (!warnings) throw std::runtime_error("run " + run.run_id + ": " + e.what());
      warnings->push_back("run " + run.run_id + " left out: " + e.what());
      continue;
    }
    if (phi_rad) phi_rad->emplace_back(ph.begin() + static_cast<long>(start), ph.end());
    RunSamples r;
    r.run_id = run.run_id;
    r.wind_run = wind;
    r.t_s.assign(t.begin() + static_cast<long>(start), t.end());
    r.theta_rad.assign(th.begin() + static_cast<long>(start), th.end());
    if (wind) {
      // Start value: the equilibrium relation on the last quarter's mean angle.
      double m = 0;
      size_t n = 0;
      for (size_t i = r.t_s.size() * 3 / 4; i < r.t_s.size(); ++i) m += r.theta_rad[i], ++n;
      model::ParamsD P;
      r.wind_guess_m_s = model::wind_from_equilibrium_m_s(P, m / static_cast<double>(n));
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::pair<double, double> theoretical_cd(const FitResult& fit,
                                         const std::vector<RunSamples>& runs) {
  const model::ParamsD& P = fit.params;
  double w = 0, wcd = 0, wre = 0;
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& v = fit.runs[k].values;
    const double W = v[static_cast<int>(RunParam::wind)];
    const auto s0 = model::state_from_spherical(P.length_m, v[static_cast<int>(RunParam::theta0)],
                                                0, v[static_cast<int>(RunParam::theta_dot0)], 0);
    const double span = runs[k].t_s.back() - runs[k].t_s.front();
    for (const auto& s : model::simulate(P, model::constant_wind({W, 0}), s0, span, 0.01)) {
      const double speed = (s.v_m_s - Eigen::Vector3d(W, 0, 0)).norm();
      if (speed < 1e-3) continue;
      const double re = model::reynolds_number(P, speed);
      const double power = speed * speed * speed;
      w += power;
      wcd += power * model::sphere_cd_correlation(re);
      wre += power * re;
    }
  }
  if (w <= 0) return {NAN, NAN};
  return {wcd / w, wre / w};
}

store::FitRecord fit_record(const FitResult& fit, const std::vector<RunSamples>& runs,
                            const std::string& model) {
  store::FitRecord rec;
  rec.model = model;
  rec.cost = fit.cost;
  rec.residual_rms_rad = fit.residual_rms_rad;
  rec.params_json = model::params_to_json(fit.params).dump();
  rec.solver_report = fit.brief_report;
  rec.converged = fit.converged;
  rec.n_samples = fit.n_samples;
  for (const Estimate& e : fit.estimates) {
    rec.covariance_params.push_back(e.run_id.empty() ? e.name : e.name + "@" + e.run_id);
    if (e.run_id.empty()) rec.params.push_back({e.name, e.value, e.sigma});
  }
  for (int i = 0; i < fit.covariance.rows(); ++i) {
    std::vector<double> row(static_cast<size_t>(fit.covariance.cols()));
    for (int j = 0; j < fit.covariance.cols(); ++j)
      row[static_cast<size_t>(j)] = fit.covariance(i, j);
    rec.covariance.push_back(row);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    store::FitRunRecord r;
    r.run_id = runs[k].run_id;
    r.t_start_s = runs[k].t_s.front();
    r.t_end_s = runs[k].t_s.back();
    r.n_samples = static_cast<std::int64_t>(runs[k].t_s.size());
    r.rms_rad = fit.runs[k].rms_rad;
    for (int i = 0; i < kNumRunParams; ++i) {
      const std::string n(name(static_cast<RunParam>(i)));
      const Estimate* e = fit.find(n, r.run_id);
      r.params.push_back({n, fit.runs[k].values[static_cast<size_t>(i)],
                          e ? std::optional<double>(e->sigma) : std::nullopt});
    }
    rec.runs.push_back(std::move(r));
  }
  return rec;
}

store::CampaignRecord stored_campaign(const store::Database& db) {
  auto campaign = store::get_campaign(db);
  if (!campaign)
    throw std::runtime_error(db.path() + ": no campaign in the store; run windbob run first");
  return std::move(*campaign);
}

FitStageOutcome run_fit_stage(const store::Database& db, const FitStageOptions& o) {
  const store::CampaignRecord campaign = stored_campaign(db);
  FitOptions fo;
  fo.base = campaign::params_from_manifest(campaign.manifest_json, campaign.manifest_path);
  fo.max_step_s = o.max_step_s;
  for (const std::string& n : o.extra_free) {
    const auto p = global_param_from_name(n);
    if (!p) throw std::invalid_argument("unknown fit parameter '" + n + "'");
    fo.free_global.insert(*p);
  }
  if (fo.free_global.count(GlobalParam::of<model::AddedMass>())) fo.base.terms.buoyancy = true;

  const std::vector<RunSamples> runs = load_fit_runs(db, true, o.include_wind_runs, o.run_ids);
  bool has_free = false;
  for (const auto& r : runs) has_free = has_free || !r.wind_run;
  if (!has_free)
    throw std::runtime_error(db.path() + ": no free-swing run with angles to fit C_d from");

  // Inputs: the options, the apparatus and each run's newest kinematics.
  nlohmann::json inputs = {{"include_wind_runs", o.include_wind_runs},
                           {"extra_free", o.extra_free},
                           {"max_step_s", o.max_step_s},
                           {"apparatus", model::params_to_json(fo.base)}};
  const bool traceable = store::trace_upstream(db, "kinematics", runs, inputs, "runs");
  const store::StageKey key{kStage, std::nullopt, params_hash(inputs)};
  if (!o.force && traceable && store::is_fresh(db, key)) {
    if (auto last = store::latest_fit(db, "base")) {
      FitStageOutcome out;
      out.skipped = true;
      out.fit = *last;
      out.message = "fit is fresh (inputs unchanged); skipped";
      return out;
    }
  }

  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    const FitResult fit = fit_trajectories(runs, fo);
    store::FitRecord rec = fit_record(fit, runs, "base");
    rec.stage_run_id = record.id();
    std::tie(rec.cd_theory, rec.reynolds) = theoretical_cd(fit, runs);
    const Estimate* cd = fit.find("cd");
    const std::string msg = fmt::format(
        "C_d = {:.4f} ± {:.4f} (theory C_d(Re = {:.3g}) = {:.3f}) from {} run(s), residual RMS "
        "{:.4f}°, {}",
        cd->value, cd->sigma, *rec.reynolds, *rec.cd_theory, runs.size(),
        fit.residual_rms_rad * kDegPerRad, fit.converged ? "converged" : "NOT converged");
    record.commit([&] {
      rec.fit_id = store::insert_fit(db, rec);
      return store::StageDone{msg, std::nullopt};
    });
    FitStageOutcome out;
    out.fit = rec;
    out.message = msg;
    return out;
  });
}

}  // namespace windbob::fit
