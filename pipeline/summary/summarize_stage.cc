#include "pipeline/summary/summarize_stage.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "pipeline/anemometer/anemometer_log.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/estimate/calibration_line.h"
#include "pipeline/estimate/settled_window.h"
#include "pipeline/estimate/window_summary.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/store/summary_budget.h"
#include "pipeline/summary/model_uncertainty.h"
#include "pipeline/summary/quality.h"
#include "pipeline/summary/uncertainty_budget.h"

namespace windbob::estimate {
namespace {

constexpr const char* kStage = "summarize";

std::optional<double> finite(double x) {
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}

// What identifies an anemometer log's content without reading it.
nlohmann::json file_stamp(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return {{"path", path}, {"missing", true}};
  const auto mtime = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  return {{"path", path}, {"size", size}, {"mtime", mtime}};
}

struct RunAnemometer {
  store::AnemometerSource source;
  std::vector<store::AnemometerReading> readings;
};

std::optional<RunAnemometer> load_anemometer(const store::RunRecord& run) {
  if (run.anemometer_log) {
    const anemometer::AnemometerLog log =
        anemometer::read_anemometer_log(*run.anemometer_log, run.video_start_clock);
    RunAnemometer a;
    a.source.log_path = *run.anemometer_log;
    a.source.unit = log.unit;
    a.source.clock_time = log.clock_time;
    for (std::size_t i = 0; i < log.t_s.size(); ++i)
      a.readings.push_back({log.t_s[i], log.speed_m_s[i]});
    return a;
  }
  if (run.anemometer_m_s) {
    RunAnemometer a;
    a.source.unit = "m/s";
    a.readings.push_back({std::nullopt, *run.anemometer_m_s});
    return a;
  }
  return std::nullopt;
}

// Where a run's wind settled, from its stored angles, and those angles (for
// the coverage). The trailing mean spans one small-swing period of the model
// the run was estimated with.
struct RunAngles {
  std::vector<double> t_s, theta_rad;
  Settling settling;
};
RunAngles run_angles(const store::Database& db, const store::RunRecord& run,
                     const std::string& model, const std::string& method) {
  RunAngles a;
  for (const store::KinematicsRow& k : store::get_kinematics(db, run.run_id)) {
    a.t_s.push_back(k.t_s);
    a.theta_rad.push_back(k.theta_rad.value_or(std::nan("")));
  }
  SettleOptions o;
  if (const auto info = store::get_estimate_info(db, run.run_id, method, model)) {
    const nlohmann::json doc = nlohmann::json::parse(info->params_json);
    const model::ParamsD P = model::params_from_json(JsonReader(doc, db.path()));
    o.smoothing_s = 2 * M_PI * std::sqrt(P.length_m / P.gravity_m_s2);
  }
  a.settling = find_settling(a.t_s, a.theta_rad, o);
  return a;
}

}  // namespace

ModelSummaries summarize_model(
    const store::Database& db, const std::vector<store::RunRecord>& runs,
    const std::map<std::string, std::vector<store::AnemometerReading>>& anemometer,
    const std::string& model, double window_s, double covariance_scale,
    const ParameterCovariance* jackknife, const std::map<std::string, double>* model_choice_m_s) {
  ModelSummaries out;
  const bool base = model == store::kBaseModel;
  // What the user measured by hand and how well (the manifest's defaults when absent).
  double length_sigma_m = campaign::Apparatus::kDefaultStringLengthUncertaintyM;
  double fps_sigma = campaign::Camera::kDefaultFpsUncertainty;
  if (const auto c = store::get_campaign(db)) {
    const campaign::ApparatusAndCamera m =
        campaign::apparatus_and_camera_from_text(c->manifest_json, c->manifest_path);
    length_sigma_m = m.apparatus.string_length_sigma_m();
    fps_sigma = m.camera.fps_sigma();
  }
  std::map<std::int64_t, std::optional<store::FitRecord>> fits;  // by fit_id, read once
  // Per method: (throttle, mean) of each summarised run, for the calibration.
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> points;
  for (const store::RunRecord& run : runs) {
    const std::vector<std::string> methods = store::estimate_methods(db, run.run_id, model);
    if (methods.empty()) {
      out.warnings.push_back("run '" + run.run_id + "' has no estimates" +
                             (base ? "; run windbob-estimate" : " with model " + model));
      continue;
    }
    const auto anem_it = anemometer.find(run.run_id);
    const std::vector<store::AnemometerReading>* anem =
        anem_it == anemometer.end() ? nullptr : &anem_it->second;
    bool anemometer_done = false;
    const RunAngles angles = run_angles(db, run, model, methods.front());
    const std::vector<store::TrackedBall> balls = store::tracked_balls(db, run.run_id);
    bool window_reported = false;
    for (const std::string& method : methods) {
      const std::vector<store::EstimateRow> rows =
          store::get_estimates(db, run.run_id, method, model);
      if (rows.empty()) continue;
      std::vector<double> t, w;
      for (const store::EstimateRow& r : rows) {
        t.push_back(r.t_s);
        // A flagged frame (dynamic residual, EKF gate) does not enter the mean.
        w.push_back(r.outlier ? std::nan("") : r.wind_m_s.value_or(std::nan("")));
      }
      const SummaryWindow sw =
          settled_window(t.front(), t.back(), angles.settling.settle_s, window_s);
      const TimeWindow window = sw.window;
      const double coverage = window_coverage(angles.t_s, angles.theta_rad, window);
      if (!window_reported) {  // the same for every method
        window_reported = true;
        if (!std::isfinite(angles.settling.settle_s)) {
          out.warnings.push_back(
              fmt::format("run '{}': no settled wind found in its angles; summarised from "
                          "{:.2f} s to {:.2f} s",
                          run.run_id, window.begin_s, window.end_s));
        }
        if (sw.short_window) {
          out.warnings.push_back(fmt::format(
              "run '{}': only {:.2f} s after the wind settled (at {:.2f} s), shorter than "
              "the {:.2f} s summary window; summarised over what there is (marked short)",
              run.run_id, window.end_s - window.begin_s, window.begin_s, window_s));
        }
        if (!(coverage >= kLowCoverage)) {
          out.warnings.push_back(
              fmt::format("run '{}': only {:.0f} % of the summary window's frames have an angle "
                          "(below {:.0f} %); its means rest on little data",
                          run.run_id, std::isfinite(coverage) ? 100 * coverage : 0.0,
                          100 * kLowCoverage));
        }
      }
      const WindowStats s = window_stats(t, w, window);
      store::SummaryRecord rec;
      // What the row rests on (quality.h).
      for (const store::TrackedBall& b : balls)
        rec.corrupt_frames +=
            b.status == "corrupt" && b.t_s >= window.begin_s && b.t_s <= window.end_s ? 1 : 0;
      if (method == "ekf" || method == "ekf_smoothed") {
        if (const auto info = store::get_estimate_info(db, run.run_id, method, model)) {
          const nlohmann::json ekf =
              nlohmann::json::parse(info->options_json).value("ekf", nlohmann::json());
          if (ekf.contains("mean_nis") && ekf["mean_nis"].is_number()) {
            rec.ekf_mean_nis = ekf["mean_nis"].get<double>();
            if (const auto band = nis_band(ekf.value("nis_samples", std::int64_t{0}))) {
              rec.ekf_nis_low = band->first;
              rec.ekf_nis_high = band->second;
            }
          }
        }
      }
      if (method == "dynamic") {
        std::int64_t flagged = 0, used = 0;
        for (const store::EstimateRow& r : rows)
          if (r.t_s >= window.begin_s && r.t_s <= window.end_s) {
            flagged += r.outlier ? 1 : 0;
            used += !r.outlier && r.wind_m_s ? 1 : 0;
          }
        if (flagged + used > 0) rec.outlier_share = static_cast<double>(flagged) / (flagged + used);
      }
      rec.run_id = run.run_id;
      rec.model = model;
      rec.method = method;
      rec.window_s = window_s;
      rec.t_begin_s = window.begin_s;
      rec.t_end_s = window.end_s;
      rec.settle_s = finite(angles.settling.settle_s);
      rec.coverage = finite(coverage);
      rec.window_short = sw.short_window;
      rec.mean_m_s = finite(s.mean);
      rec.std_m_s = s.n > 1 ? finite(s.std) : std::nullopt;
      rec.n = static_cast<std::int64_t>(s.n);
      rec.u_scatter_m_s = finite(batch_mean_sigma(t, w, window));
      // A 3-D method's direction over the same window (ψ stays well inside
      // ±180°, so the plain mean is the circular one).
      std::vector<double> dir;
      bool has_dir = false;
      for (const store::EstimateRow& r : rows) {
        dir.push_back(r.outlier ? std::nan("") : r.wind_dir_deg.value_or(std::nan("")));
        has_dir = has_dir || r.wind_dir_deg.has_value();
      }
      if (has_dir) {
        const WindowStats d = window_stats(t, dir, window);
        rec.dir_mean_deg = finite(d.mean);
        rec.dir_std_deg = d.n > 1 ? finite(d.std) : std::nullopt;
      }
      const store::FitRecord* fit_used = nullptr;  // with the parameters it gave
      model::ParamsD P_used;
      if (const auto info = store::get_estimate_info(db, run.run_id, method, model);
          info && info->fit_id && rec.mean_m_s) {
        auto [it, fresh] = fits.try_emplace(*info->fit_id);
        if (fresh) it->second = store::get_fit(db, *info->fit_id);
        if (it->second) {
          const nlohmann::json doc = nlohmann::json::parse(info->params_json);
          const model::ParamsD P = model::params_from_json(JsonReader(doc, db.path()));
          fit_used = &*it->second;
          P_used = P;
          double u_model = std::sqrt(covariance_scale) *
                           wind_sigma_from_fit(P, *rec.mean_m_s, it->second->covariance_params,
                                               it->second->covariance);
          if (jackknife && !jackknife->matrix.empty())
            u_model = std::max(u_model, wind_sigma_from_fit(P, *rec.mean_m_s, jackknife->names,
                                                            jackknife->matrix));
          rec.u_model_m_s = finite(u_model);
          // The angle is known no better than the fitted model reproduces the
          // measured angles (tracking error beyond the still ball's noise).
          rec.u_angle_m_s =
              finite(std::abs(wind_per_angle(P, *rec.mean_m_s)) * it->second->residual_rms_rad);
        }
      }
      if (fit_used && rec.mean_m_s && rec.u_model_m_s) {
        // The budget: every source in quadrature is the mean's uncertainty.
        BudgetInputs in;
        in.wind_m_s = *rec.mean_m_s;
        in.u_scatter_m_s = rec.u_scatter_m_s.value_or(std::nan(""));
        in.u_fitted_m_s = *rec.u_model_m_s;
        const store::FitRecord& fit = *fit_used;
        in.cd_sigma = std::nan("");
        bool length_fitted = false;
        for (const store::FitParam& p : fit.params) {
          if (p.param == "cd" && p.sigma) in.cd_sigma = std::sqrt(covariance_scale) * *p.sigma;
          length_fitted = length_fitted || p.param == "length_m";
        }
        in.theta_tracking_rad = fit.residual_rms_rad;
        in.pivot_sigma_px = in.pivot_to_rest_px = std::nan("");
        if (const auto ref = store::get_reference(db, run.run_id)) {
          // A fitted pivot's own σ (the RMS of its two axes: the budget takes the
          // error as isotropic), else its circle fit's RMS, else a hand-read one.
          if (ref->pivot_sigma_x_px && ref->pivot_sigma_y_px)
            in.pivot_sigma_px = std::sqrt(0.5 * (*ref->pivot_sigma_x_px * *ref->pivot_sigma_x_px +
                                                 *ref->pivot_sigma_y_px * *ref->pivot_sigma_y_px));
          else if (ref->pivot_source == "fit" && ref->pivot_fit_rms_px)
            in.pivot_sigma_px = *ref->pivot_fit_rms_px;
          else
            in.pivot_sigma_px = kManifestPivotSigmaPx;
          in.pivot_to_rest_px = ref->length_px.value_or(std::nan(""));
        }
        in.string_length_sigma_m = length_sigma_m;
        in.length_fitted = length_fitted;
        in.fps_sigma = fps_sigma;
        if (model_choice_m_s)
          if (const auto c = model_choice_m_s->find(run.run_id); c != model_choice_m_s->end())
            in.model_choice_m_s = c->second;
        const UncertaintyBudget budget = uncertainty_budget(P_used, in);
        for (const BudgetLine& l : budget.lines) {
          out.budget.push_back({run.run_id, method, l.source, finite(l.input_sigma), l.input_unit,
                                finite(l.sensitivity), finite(l.u_m_s), model});
        }
        rec.u_m_s = budget.combined_m_s;
      } else if (rec.u_scatter_m_s || rec.u_model_m_s || rec.u_angle_m_s) {
        const double a = rec.u_scatter_m_s.value_or(0), b = rec.u_model_m_s.value_or(0),
                     c = rec.u_angle_m_s.value_or(0);
        rec.u_m_s = std::sqrt(a * a + b * b + c * c);
      }
      if (anem) {
        std::vector<double> at, av;
        for (const store::AnemometerReading& r : *anem) {
          // A single reading stands for the whole run.
          at.push_back(r.t_s.value_or(0.5 * (window.begin_s + window.end_s)));
          av.push_back(r.speed_m_s);
        }
        const WindowStats a = window_stats(at, av, window);
        rec.anemometer_n = static_cast<std::int64_t>(a.n);
        rec.anemometer_mean_m_s = finite(a.mean);
        rec.anemometer_std_m_s = a.n > 1 ? finite(a.std) : std::nullopt;
        if (a.n == 0 && !anemometer_done && base)
          out.warnings.push_back("run '" + run.run_id +
                                 "': no anemometer reading inside the summary window");
        if (!anemometer_done && base && rec.anemometer_mean_m_s && run.throttle_pct) {
          points["anemometer"].first.push_back(*run.throttle_pct);
          points["anemometer"].second.push_back(*rec.anemometer_mean_m_s);
        }
        anemometer_done = true;
      }
      if (rec.mean_m_s && run.throttle_pct) {
        points[method].first.push_back(*run.throttle_pct);
        points[method].second.push_back(*rec.mean_m_s);
      }
      rec.suspect = suspect_reasons(rec);
      if (!rec.suspect.empty()) {
        std::string why;
        for (const std::string& r : rec.suspect) why += (why.empty() ? "" : "; ") + r;
        out.warnings.push_back("run '" + run.run_id + "' " + method + ": suspect: " + why);
      }
      out.summaries.push_back(rec);
    }
  }

  for (const auto& [method, xy] : points) {
    try {
      const CalibrationLine line = fit_calibration_line(xy.first, xy.second);
      store::CalibrationRecord c{method,
                                 window_s,
                                 static_cast<std::int64_t>(line.n),
                                 line.slope_m_s_per_pct,
                                 line.slope_sigma_m_s_per_pct,
                                 line.intercept_m_s,
                                 line.intercept_sigma_m_s,
                                 line.slope_intercept_correlation,
                                 line.residual_rms_m_s,
                                 model};
      out.calibrations.push_back(c);
    } catch (const std::invalid_argument& e) {
      out.warnings.push_back(method + ": no calibration line: " + e.what());
    }
  }
  return out;
}

SummarizeOutcome run_summarize_stage(const store::Database& db, const SummarizeOptions& o) {
  const std::vector<store::RunRecord> runs = store::list_wind_runs(db, o.run_ids);

  nlohmann::json inputs = {{"window_s", o.window_s}};
  // The budget's hand-measured uncertainties (the rest comes in with the estimates).
  if (const auto c = store::get_campaign(db)) {
    const campaign::ApparatusAndCamera m =
        campaign::apparatus_and_camera_from_text(c->manifest_json, c->manifest_path);
    inputs["string_length_sigma_m"] = m.apparatus.string_length_sigma_m();
    inputs["fps_sigma"] = m.camera.fps_sigma();
  }
  bool traceable = true;
  for (const store::RunRecord& r : runs) {
    const auto est = store::latest_ok_stage_run(db, "estimate", r.run_id);
    traceable = traceable && est.has_value();
    inputs["runs"][r.run_id] = {{"estimate", est ? est->stage_run_id : -1},
                                {"throttle_pct", r.throttle_pct ? *r.throttle_pct : -1.0},
                                {"anemometer_m_s", r.anemometer_m_s ? *r.anemometer_m_s : -1.0},
                                {"video_start_clock", r.video_start_clock.value_or("")},
                                {"log", r.anemometer_log ? file_stamp(*r.anemometer_log)
                                                         : nlohmann::json()}};
  }
  const store::StageKey key{kStage, std::nullopt, params_hash(inputs)};
  SummarizeOutcome out;
  if (!o.force && traceable && store::is_fresh(db, key)) {
    out.skipped = true;
    out.summaries = store::list_summaries(db);
    out.calibrations = store::list_calibrations(db);
    out.budget = store::list_summary_budget(db);
    out.message = "summaries are fresh (inputs unchanged); skipped";
    return out;
  }

  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    std::map<std::string, RunAnemometer> anemometers;
    std::map<std::string, std::vector<store::AnemometerReading>> readings;
    for (const store::RunRecord& run : runs)
      if (std::optional<RunAnemometer> a = load_anemometer(run)) {
        readings[run.run_id] = a->readings;
        anemometers[run.run_id] = std::move(*a);
      }
    ModelSummaries m = summarize_model(db, runs, readings, store::kBaseModel, o.window_s);
    out.summaries = std::move(m.summaries);
    out.calibrations = std::move(m.calibrations);
    out.warnings = std::move(m.warnings);
    out.budget = std::move(m.budget);

    out.message = fmt::format(
        "{} summaries over the last {:.1f} s after settling, {} calibration lines, {} warning(s)",
        out.summaries.size(), o.window_s, out.calibrations.size(), out.warnings.size());
    std::string full = out.message;
    for (const std::string& w : out.warnings) full += "; " + w;

    record.commit([&] {
      for (const auto& [run_id, a] : anemometers)
        store::replace_anemometer(db, run_id, a.source, a.readings);
      store::replace_summaries(db, out.summaries, out.calibrations);
      store::replace_summary_budget(db, out.budget);
      return store::StageDone{full, std::nullopt};
    });
    // Read back in the store's order (by throttle).
    out.summaries = store::list_summaries(db);
    out.calibrations = store::list_calibrations(db);
    out.budget = store::list_summary_budget(db);
    return out;
  });
}

std::string format_summary_table(const std::vector<store::RunRecord>& runs,
                                 const std::vector<store::SummaryRecord>& summaries,
                                 const std::vector<store::CalibrationRecord>& calibrations) {
  static const char* const kMethods[] = {"equilibrium", "dynamic", "ekf", "ekf_smoothed"};
  std::map<std::string, std::map<std::string, const store::SummaryRecord*>> by_run;
  for (const store::SummaryRecord& s : summaries) by_run[s.run_id][s.method] = &s;
  auto cell = [](std::optional<double> mean, std::optional<double> std) {
    if (!mean) return std::string("—");
    if (std) return fmt::format("{:.2f} ± {:.2f}", *mean, *std);
    return fmt::format("{:.2f}", *mean);
  };
  std::string out;
  double window = summaries.empty() ? 0 : summaries.front().window_s;
  out += fmt::format(
      "wind (m/s), mean ± std over the last {:.0f} s of each run after the wind settled; "
      "coverage: share of the window's frames with an angle\n",
      window);
  out += fmt::format("{:<12} {:>8} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>8}\n", "run",
                     "throttle", "equilibrium", "dynamic", "ekf", "ekf_smoothed", "anemometer",
                     "window (s)", "coverage");
  bool any_short = false, any_low = false;
  // Per run: each reason a number is suspect (quality.h), with the methods it concerns.
  std::map<std::string, std::map<std::string, std::vector<std::string>>> suspect_notes;
  std::map<std::string, std::vector<std::string>> suspect_order;
  for (const store::RunRecord& r : runs) {
    if (r.kind != "wind") continue;
    const auto it = by_run.find(r.run_id);
    std::string cols[5];
    const store::SummaryRecord* any = nullptr;
    for (int m = 0; m < 4; ++m) {
      const store::SummaryRecord* s = nullptr;
      if (it != by_run.end()) {
        const auto f = it->second.find(kMethods[m]);
        if (f != it->second.end()) s = f->second;
      }
      cols[m] = s ? cell(s->mean_m_s, s->std_m_s) : "—";
      if (s) any = s;
      if (s && !s->suspect.empty()) {
        cols[m] += "!";  // the footnote below says why
        for (const std::string& why : s->suspect) {
          auto& methods = suspect_notes[r.run_id][why];
          if (methods.empty()) suspect_order[r.run_id].push_back(why);
          methods.push_back(kMethods[m]);
        }
      }
    }
    cols[4] = any ? cell(any->anemometer_mean_m_s, any->anemometer_std_m_s) : "—";
    std::string thr = "—", span = "—", cov = "—";
    if (r.throttle_pct) thr = fmt::format("{:.0f} %", *r.throttle_pct);
    std::string marks;
    if (any) {
      span = fmt::format("{:.1f}–{:.1f}", any->t_begin_s, any->t_end_s);
      if (any->coverage) cov = fmt::format("{:.0f} %", 100 * *any->coverage);
      if (any->window_short) {
        marks += " short";
        any_short = true;
      }
      if (!any->coverage || *any->coverage < kLowCoverage) {
        marks += " low-coverage";
        any_low = true;
      }
      if (!any->settle_s) marks += " unsettled";
    } else {
      marks = " (no summary)";
    }
    // Columns padded by display width: "–" and "—" are one column, three bytes.
    out += fmt::format("{:<12} {:>8} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>8}{}\n", r.run_id,
                       thr, cols[0], cols[1], cols[2], cols[3], cols[4], span, cov, marks);
  }
  for (const store::RunRecord& r : runs) {
    const auto it = suspect_order.find(r.run_id);
    if (it == suspect_order.end()) continue;
    std::string note = "! " + r.run_id + " suspect:";
    const size_t n_methods = by_run[r.run_id].size();
    for (size_t i = 0; i < it->second.size(); ++i) {
      const std::string& why = it->second[i];
      const auto& methods = suspect_notes[r.run_id][why];
      note += (i ? "; " : " ") + why;
      if (methods.size() < n_methods) {
        note += " (";
        for (size_t k = 0; k < methods.size(); ++k) note += (k ? ", " : "") + methods[k];
        note += ")";
      }
    }
    out += note + "\n";
  }
  if (any_short) {
    out += fmt::format(
        "short: less than {:.0f} s after the wind settled; the mean is over what there "
        "is\n",
        window);
  }
  if (any_low) {
    out += fmt::format("low-coverage: angles on fewer than {:.0f} % of the window's frames\n",
                       100 * kLowCoverage);
  }
  if (!calibrations.empty()) out += "calibration: wind = intercept + slope · throttle\n";
  for (const store::CalibrationRecord& c : calibrations) {
    const std::string slope =
        c.slope_sigma_m_s_per_pct
            ? fmt::format("{:.4f} ± {:.4f}", c.slope_m_s_per_pct, *c.slope_sigma_m_s_per_pct)
            : fmt::format("{:.4f}", c.slope_m_s_per_pct);
    const std::string icpt = c.intercept_sigma_m_s ? fmt::format("{:.3f} ± {:.3f}", c.intercept_m_s,
                                                                 *c.intercept_sigma_m_s)
                                                   : fmt::format("{:.3f}", c.intercept_m_s);
    out += fmt::format("  {:<13} slope {} m/s per %, intercept {} m/s, rms {:.3f} m/s ({} runs)\n",
                       c.method, slope, icpt, c.residual_rms_m_s, static_cast<long long>(c.n_runs));
  }
  return out;
}

}  // namespace windbob::estimate
