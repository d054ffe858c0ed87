#include "pipeline/summary/reestimate_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "pipeline/core/json_reader.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/fit/fit_stage.h"
#include "pipeline/fit/jackknife.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/store/summary_budget.h"

namespace windbob::estimate {
namespace {
constexpr const char* kStage = "reestimate";

// The diagnosed model refitted once per wind run, each time without that run:
// how much the campaign's runs disagree about the shared parameters.
ParameterCovariance jackknife_of_final_fit(const store::Database& db, const store::FitRecord& fit,
                                           const model::ParamsD& P, double time_scale) {
  const std::vector<fit::RunSamples> samples = fit::load_fit_runs(db, true, true, {});
  fit::FitOptions fo;
  fo.base = P;
  fo.time_scale = time_scale;
  fo.free_global.clear();
  for (const store::FitParam& p : fit.params)
    if (const auto g = fit::global_param_from_name(p.param)) fo.free_global.insert(*g);
  // Warm start from the full fit's nuisance terms, as the diagnosis fitted them.
  bool warm = true;
  for (const fit::RunSamples& s : samples) {
    const store::FitRunRecord* r = nullptr;
    for (const auto& x : fit.runs)
      if (x.run_id == s.run_id) r = &x;
    if (!r) {
      warm = false;
      break;
    }
    std::array<double, fit::kNumRunParams> v{};
    for (int i = 0; i < fit::kNumRunParams; ++i)
      for (const store::FitParam& p : r->params)
        if (p.param == fit::name(static_cast<fit::RunParam>(i))) v[i] = p.value;
    fo.initial_runs.push_back(v);
  }
  if (warm) {
    fo.first_horizon_s = 1e9;
    fo.max_iterations_per_horizon = 100;
  } else {
    fo.initial_runs.clear();
  }
  std::vector<std::size_t> wind;
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (samples[k].wind_run) wind.push_back(k);
  const fit::GlobalCovariance c = fit::jackknife_globals(samples, fo, wind);
  return {c.names, c.matrix};
}
}  // namespace

std::map<std::string, double> model_choice_uncertainty(const store::DiagnosisRecord& d) {
  std::set<std::string> terms;
  std::string rest = d.final_model;  // "base + a + b"
  for (std::size_t pos; (pos = rest.find(" + ")) != std::string::npos; rest.erase(0, pos + 3))
    terms.insert(rest.substr(0, pos));
  terms.insert(rest);
  // step → effect → run → wind
  std::map<int, std::map<std::string, std::map<std::string, double>>> winds;
  const std::string prefix = store::kLookAlikeWindMetric;
  for (const store::DiscrepancyMetric& m : d.metrics)
    if (m.value && m.metric.rfind(prefix, 0) == 0)
      winds[m.step][m.metric.substr(prefix.size())][m.run_id] = *m.value;
  std::map<std::string, double> u2;
  for (const auto& [step, group] : winds) {
    const std::map<std::string, double>* chosen = nullptr;
    for (const auto& [effect, runs] : group)
      if (terms.count(effect)) chosen = &runs;
    if (!chosen) continue;
    for (const auto& [run, w_chosen] : *chosen) {
      double sum2 = 0;
      int n = 0;
      for (const auto& [effect, runs] : group)
        if (const auto it = runs.find(run); it != runs.end()) {
          sum2 += (it->second - w_chosen) * (it->second - w_chosen);
          ++n;
        }
      if (n > 1) u2[run] += sum2 / n;
    }
  }
  std::map<std::string, double> out;
  for (const auto& [run, v] : u2) out[run] = std::sqrt(v);
  return out;
}

AngleHistory on_true_clock(const AngleHistory& h, double time_scale) {
  if (!(time_scale > 0)) throw std::invalid_argument("time scale must be > 0");
  AngleHistory out = h;
  for (std::size_t k = 0; k < out.size(); ++k) {
    out.t_s[k] *= time_scale;
    out.theta_dot_rad_s[k] /= time_scale;
    out.theta_ddot_rad_s2[k] /= time_scale * time_scale;
  }
  return out;
}

ReestimateOutcome run_reestimate_stage(const store::Database& db, const ReestimateOptions& o) {
  const auto diagnosis = store::get_diagnosis(db);
  if (!diagnosis)
    throw std::runtime_error(db.path() + ": no diagnosis in the store; run windbob-diagnose first");
  if (!diagnosis->final_fit_id)
    throw std::runtime_error(db.path() +
                             ": the diagnosis has no final fit; run windbob-diagnose again");
  const auto fit = store::get_fit(db, *diagnosis->final_fit_id);
  if (!fit)
    throw std::runtime_error(db.path() + ": the diagnosis's final fit " +
                             std::to_string(*diagnosis->final_fit_id) +
                             " is missing; run windbob-diagnose again");

  const std::vector<store::RunRecord> runs = store::list_wind_runs(db);

  const nlohmann::json options_json = options_to_json(o.methods);
  nlohmann::json inputs = {{"diagnosis", diagnosis->stage_run_id.value_or(-1)},
                           {"final_fit", *diagnosis->final_fit_id},
                           {"model", diagnosis->final_model},
                           {"options", options_json},
                           {"window_s", o.window_s}};
  // The anemometer readings come from the summarize stage's parse of the logs.
  const auto summarize = store::latest_ok_stage_run(db, "summarize", std::nullopt);
  inputs["summarize"] = summarize ? summarize->stage_run_id : -1;
  const bool traceable =
      store::trace_upstream(db, "kinematics", runs, inputs, "runs") && summarize.has_value();
  const store::StageKey key{kStage, std::nullopt, params_hash(inputs)};

  ReestimateOutcome out;
  out.model = diagnosis->final_model;
  if (!o.force && traceable && store::is_fresh(db, key)) {
    out.skipped = true;
    out.message = "estimates with " + out.model + " are fresh (inputs unchanged); skipped";
    return out;
  }

  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    if (out.model == store::kBaseModel) {
      record.commit([&] {
        store::delete_non_base_estimates(db);
        out.message = "the diagnosis added nothing to the base model; the base estimates stand";
        return store::StageDone{out.message, std::nullopt};
      });
      return out;
    }

    const nlohmann::json params_doc = nlohmann::json::parse(fit->params_json);
    const model::ParamsD P = model::params_from_json(
        JsonReader(params_doc, db.path() + " (fit " + std::to_string(fit->fit_id) + ")"));
    const store::FitParam* ts = fit->find("time_scale");
    const double time_scale = ts ? ts->value : 1.0;
    nlohmann::json params_json = model::params_to_json(P);
    if (time_scale != 1.0) params_json["time_scale"] = time_scale;

    const auto started = std::chrono::steady_clock::now();
    std::size_t frames = 0;
    std::vector<RunEstimates> estimates(runs.size());
    std::vector<bool> ok(runs.size(), false);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      try {
        const AngleHistory h = history_from_rows(store::get_kinematics(db, runs[i].run_id));
        if (h.size() == 0)
          throw std::runtime_error("no kinematics rows; run windbob-kinematics first");
        estimates[i] = estimate_run(P, on_true_clock(h, time_scale), o.methods);
        ok[i] = true;
        frames += h.size();
        out.runs.push_back(
            {runs[i].run_id, RunOutcome::Status::kOk,
             fmt::format("EKF ends at {:.3f} m/s", estimates[i].ekf.wind_m_s.back())});
      } catch (const std::exception& e) {
        out.runs.push_back({runs[i].run_id, RunOutcome::Status::kFailed, e.what()});
      }
    }

    // Outside the write transaction: a minute of refits at most. Without it the
    // parameter part rests on the solver's covariance alone, and the log says so.
    ParameterCovariance jackknife;
    std::string jackknife_note;
    try {
      jackknife = jackknife_of_final_fit(db, *fit, P, time_scale);
      if (jackknife.matrix.empty()) jackknife_note = "; no leave-one-run-out spread (too few runs)";
    } catch (const std::exception& e) {
      jackknife_note = std::string("; no leave-one-run-out refit: ") + e.what();
    }

    record.commit([&] {
      store::delete_non_base_estimates(db);
      for (std::size_t i = 0; i < runs.size(); ++i)
        if (ok[i])
          store_run_estimates(db, runs[i].run_id, out.model, record.id(), fit->fit_id, params_json,
                              options_json, estimates[i]);
      std::map<std::string, std::vector<store::AnemometerReading>> readings;
      for (const store::RunRecord& r : runs) {
        auto a = store::get_anemometer(db, r.run_id);
        if (!a.empty()) readings[r.run_id] = std::move(a);
      }
      // The fit's covariance treats every sample as independent; the diagnosis
      // measured how many effectively are (its last step's pooled N_eff).
      const std::map<std::string, double> model_choice = model_choice_uncertainty(*diagnosis);
      double covariance_scale = 1;
      int last_step = 0;
      for (const store::DiscrepancyMetric& m : diagnosis->metrics)
        last_step = std::max(last_step, m.step);
      for (const store::DiscrepancyMetric& m : diagnosis->metrics)
        if (m.step == last_step && m.run_id.empty() && m.metric == "n_eff" && m.value &&
            *m.value > 0)
          covariance_scale = std::max(1.0, static_cast<double>(fit->n_samples) / *m.value);
      out.summaries = summarize_model(db, runs, readings, out.model, o.window_s, covariance_scale,
                                      &jackknife, &model_choice);
      store::replace_summaries(db, out.summaries.summaries, out.summaries.calibrations, out.model);
      store::replace_summary_budget(db, out.summaries.budget, out.model);
      std::size_t failed = 0;
      for (const RunOutcome& r : out.runs) failed += r.status == RunOutcome::Status::kFailed;
      out.message =
          fmt::format("{} wind run(s) estimated again with {}{}, {} summaries, {} failed",
                      runs.size() - failed, out.model,
                      time_scale != 1.0 ? fmt::format(" (time scale {:.5f})", time_scale) : "",
                      out.summaries.summaries.size(), failed);
      out.message += jackknife_note;
      std::string full = out.message;
      for (const RunOutcome& r : out.runs)
        if (r.status == RunOutcome::Status::kFailed) full += "; " + r.run_id + ": " + r.message;
      for (const std::string& w : out.summaries.warnings) full += "; " + w;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      return store::StageDone{full,
                              seconds > 0 ? std::optional<double>(frames / seconds) : std::nullopt};
    });
    return out;
  });
}

}  // namespace windbob::estimate
