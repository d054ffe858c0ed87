#include "pipeline/diagnose/diagnose_stage.h"

#include <chrono>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "pipeline/config/apparatus.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/fit/fit_stage.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::diagnose {

namespace {
constexpr const char* kStage = "diagnose";

void add_metrics(std::vector<store::DiscrepancyMetric>& out, int step, const Disagreement& d) {
  auto put = [&](const std::string& run, const std::string& name, std::optional<double> v) {
    out.push_back({step, run, name, v});
  };
  put("", "rms_rad", d.rms_rad);
  put("", "noise_rad", d.noise_rad);
  put("", "n_eff", d.n_eff);
  // Dependence on wind: slope of the wind runs' early period shift against W.
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const RunMetrics& m : d.runs) {
    if (!m.wind_run || !std::isfinite(m.period_shift[0])) continue;
    sw += 1, sx += m.wind_m_s, sy += m.period_shift[0];
    sxx += m.wind_m_s * m.wind_m_s, sxy += m.wind_m_s * m.period_shift[0];
  }
  if (sw >= 2 && sw * sxx - sx * sx > 0)
    put("", "period_shift_per_m_s", (sw * sxy - sx * sy) / (sw * sxx - sx * sx));
  static const char* thirds[] = {"early", "middle", "late"};
  for (const RunMetrics& m : d.runs) {
    put(m.run_id, "rms_rad", m.rms_rad);
    put(m.run_id, "noise_rad", m.noise_rad);
    put(m.run_id, "correlation_samples", m.correlation_len);
    for (int i = 0; i < 3; ++i) {
      put(m.run_id, std::string("period_shift_") + thirds[i], m.period_shift[i]);
      put(m.run_id, std::string("amplitude_shift_") + thirds[i], m.amplitude_shift[i]);
    }
    put(m.run_id, "spectrum_peak_hz", m.spectrum_peak_hz);
    put(m.run_id, "spectrum_peak_fraction", m.spectrum_peak_fraction);
    put(m.run_id, "low_frequency_fraction", m.low_frequency_fraction);
    if (m.wind_run) {
      put(m.run_id, "wind_m_s", m.wind_m_s);
      put(m.run_id, "asymmetry_rad", m.asymmetry_rad);
      put(m.run_id, "late_excess", m.late_excess);
    }
    if (m.phi_mean_rad) {
      put(m.run_id, "phi_mean_rad", m.phi_mean_rad);
      put(m.run_id, "phi_noise_rad", m.phi_noise_rad);
    }
  }
}

// The log's line: the final model and each effect named, with its verdict.
std::string outcome_message(const store::DiagnosisRecord& record) {
  std::string named;
  for (const auto& r : record.rows)
    if (r.verdict == "added" || r.verdict == "ambiguous")
      named += (named.empty() ? "" : ", ") + r.effect + " (" + r.verdict + ")";
  return "final model " + record.final_model + (named.empty() ? ", nothing named" : ": " + named);
}
}  // namespace

store::DiagnosisRecord diagnosis_record(const Diagnosis& d) {
  store::DiagnosisRecord rec;
  for (size_t i = 0; i < d.model.size(); ++i) rec.final_model += (i ? " + " : "") + d.model[i];
  rec.summary = d.summary;
  for (const DiagnoseStep& st : d.steps) {
    add_metrics(rec.metrics, st.step, st.before);
    for (const auto& [effect, winds] : st.look_alike_winds_m_s)
      for (const auto& [run, w] : winds)
        rec.metrics.push_back({st.step, run, std::string(store::kLookAlikeWindMetric) + effect, w});
    for (const CandidateOutcome& c : st.candidates) {
      store::DiscrepancyRow r;
      r.step = c.step;
      r.effect = c.effect;
      r.parameter = c.parameter;
      if (c.effect != "none") r.value = c.value, r.sigma = c.sigma, r.score = c.score;
      r.rms_before_rad = c.rms_before_rad;
      r.rms_after_rad = c.rms_after_rad;
      r.verdict = c.verdict;
      r.explained = c.explained;
      r.heldout_rms_before_rad = c.heldout_rms_before_rad;
      r.heldout_rms_after_rad = c.heldout_rms_after_rad;
      r.message = c.message;
      for (const RunGap& g : c.runs)
        r.runs.push_back({g.run_id, g.rms_before_rad, g.rms_after_rad});
      rec.rows.push_back(std::move(r));
    }
  }
  return rec;
}

DiagnoseStageOutcome run_diagnose_stage(const store::Database& db, const DiagnoseStageOptions& o) {
  const store::CampaignRecord campaign = fit::stored_campaign(db);
  DiagnoseOptions dopt;
  dopt.manifest = campaign::params_from_manifest(campaign.manifest_json, campaign.manifest_path);
  {
    const auto known =
        campaign::apparatus_and_camera_from_text(campaign.manifest_json, campaign.manifest_path);
    dopt.priors = MeasurementPriors(known.apparatus, known.camera);
  }
  dopt.effects = o.effects;
  dopt.max_steps = o.max_steps;
  dopt.num_threads = o.num_threads;
  for (const auto& e : o.effects)
    if (!find_candidate(e)) throw std::invalid_argument("unknown candidate effect '" + e + "'");

  DiagnoseStageOutcome out;
  std::vector<std::vector<double>> phi;
  const std::vector<fit::RunSamples> samples =
      fit::load_fit_runs(db, true, true, o.run_ids, &out.warnings, &phi);
  if (samples.empty()) throw std::runtime_error(db.path() + ": no run with angles to diagnose");
  bool has_free = false;
  for (const auto& s : samples) has_free = has_free || !s.wind_run;
  if (!has_free)
    out.warnings.push_back(
        "no free-swing run: C_d and the wind of each run are told apart by the wind runs' dynamics "
        "alone");

  nlohmann::json inputs = {{"effects", o.effects},
                           {"max_steps", o.max_steps},
                           {"apparatus", model::params_to_json(dopt.manifest)},
                           {"priors",
                            {{"length_sigma_m", dopt.priors.length_sigma_m},
                             {"fps_sigma", dopt.priors.fps_sigma},
                             {"ball_mass_sigma_kg", dopt.priors.ball_mass_sigma_kg},
                             {"ball_diameter_sigma_m", dopt.priors.ball_diameter_sigma_m}}}};
  const bool traceable = store::trace_upstream(db, "kinematics", samples, inputs, "runs");
  const store::StageKey key{kStage, std::nullopt, params_hash(inputs)};
  if (!o.force && traceable && store::is_fresh(db, key)) {
    if (auto last = store::get_diagnosis(db)) {
      out.skipped = true;
      out.record = *last;
      out.message = outcome_message(out.record);
      return out;
    }
  }

  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    std::vector<DiagnoseRun> runs;
    for (size_t k = 0; k < samples.size(); ++k) runs.push_back({samples[k], phi[k]});
    const auto t0 = std::chrono::steady_clock::now();
    const Diagnosis d = diagnose(runs, dopt);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    store::DiagnosisRecord rec = diagnosis_record(d);
    rec.stage_run_id = record.id();
    rec.elapsed_s = elapsed;
    record.commit([&] {
      store::FitRecord base = fit::fit_record(d.base_fit, samples, "diagnose_base");
      base.stage_run_id = record.id();
      rec.base_fit_id = store::insert_fit(db, base);
      store::FitRecord fin = fit::fit_record(d.final_fit, samples, "diagnose_final");
      fin.stage_run_id = record.id();
      rec.final_fit_id = store::insert_fit(db, fin);
      store::replace_diagnosis(db, rec);
      // Estimates with the previous diagnosis's model no longer stand.
      store::delete_non_base_estimates(db);
      std::string named;
      for (const auto& e : d.named) named += (named.empty() ? "" : ", ") + e;
      return store::StageDone{"final model " + rec.final_model +
                                  (named.empty() ? " (nothing named)" : ""),
                              std::nullopt};
    });
    out.record = store::get_diagnosis(db).value();
    out.message = outcome_message(out.record);
    return out;
  });
}

}  // namespace windbob::diagnose
