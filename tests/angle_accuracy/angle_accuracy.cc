#include "tests/angle_accuracy/angle_accuracy.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "pipeline/core/json_reader.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/kinematics.h"

namespace windbob::testing {

std::vector<RunAccuracy> angle_accuracy(const store::Database& db, const std::string& truth_json) {
  const nlohmann::json truth = JsonReader::parse_file(truth_json);
  const auto pivot = truth.at("camera").at("pivot_px");
  std::vector<RunAccuracy> out;
  for (const auto& run : truth.at("runs")) {
    RunAccuracy a;
    a.run_id = run.at("id").get<std::string>();
    a.kind = run.at("kind").get<std::string>();
    const auto& f = run.at("frames");
    const auto& theta_true = f.at("theta_xz_rad");
    const auto& occluded = f.at("occluded");
    a.frames = static_cast<int>(theta_true.size());
    // From the truth, so frames the store has no row for count as missed.
    for (const auto& o : occluded) ++(o.get<bool>() ? a.frames_occluded : a.frames_visible);
    double ss = 0;
    for (const auto& r : store::get_kinematics(db, a.run_id)) {
      if (r.frame < 0 || r.frame >= a.frames || !r.theta_rad) continue;
      if (occluded.at(r.frame).get<bool>()) {
        ++a.theta_on_occluded;
        continue;
      }
      ++a.frames_with_theta;
      const double e =
          (*r.theta_rad - theta_true.at(r.frame).get<double>()) * 180 / std::numbers::pi;
      ss += e * e;
      a.theta_max_deg = std::max(a.theta_max_deg, std::abs(e));
    }
    a.theta_rms_deg = a.frames_with_theta ? std::sqrt(ss / a.frames_with_theta) : NAN;
    if (const auto ref = store::get_reference(db, a.run_id))
      a.pivot_error_px = std::hypot(ref->pivot_x_px - pivot.at(0).get<double>(),
                                    ref->pivot_y_px - pivot.at(1).get<double>());
    else
      a.pivot_error_px = NAN;
    out.push_back(a);
  }
  return out;
}

WindAccuracy wind_accuracy(const store::Database& db, const std::string& truth_json) {
  const nlohmann::json truth = JsonReader::parse_file(truth_json);
  WindAccuracy w;
  w.cd_true = truth.at("drag_coefficient").get<double>();
  if (const auto fit = store::latest_fit(db, "base"))
    if (const auto* cd = fit->find("cd")) w.cd_fitted = cd->value;
  const auto summaries = store::list_summaries(db);
  for (const auto& run : truth.at("runs")) {
    if (run.at("kind").get<std::string>() != "wind") continue;
    EkfAccuracy e;
    e.run_id = run.at("id").get<std::string>();
    e.truth_mean_m_s = run.at("wind_speed_last10s_mean_m_s").get<double>();
    for (const auto& s : summaries)
      if (s.run_id == e.run_id && s.method == "ekf") {
        e.ekf_mean_m_s = s.mean_m_s;
        e.window_s = s.window_s;
      }
    w.runs.push_back(e);
  }
  return w;
}

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// NaN never meets a target: a missing measurement is a miss.
TargetCheck at_most(std::string what, double measured, double limit, const std::string& unit) {
  return {std::move(what), measured, "<= " + fmt("%g", limit) + unit, measured <= limit};
}

}  // namespace

std::vector<TargetCheck> check_targets(const std::vector<RunAccuracy>& angles,
                                       const WindAccuracy* wind, const Targets& t) {
  std::vector<TargetCheck> out;
  for (const auto& a : angles) {
    const bool is_wind = a.kind == "wind";
    out.push_back(at_most(a.run_id + " theta rms", a.theta_rms_deg,
                          is_wind ? t.wind_theta_rms_deg : t.free_theta_rms_deg, " deg"));
    const double detected_pct =
        a.frames_visible ? 100.0 * a.frames_with_theta / a.frames_visible : NAN;
    out.push_back({a.run_id + " detected of visible frames", detected_pct,
                   ">= " + fmt("%g", 100 * t.min_detected_fraction) + " %",
                   detected_pct >= 100 * t.min_detected_fraction});
    out.push_back(at_most(a.run_id + " detections on the " + std::to_string(a.frames_occluded) +
                              " occluded frames",
                          a.theta_on_occluded, 0, ""));
    out.push_back(
        at_most(a.run_id + " pivot error", a.pivot_error_px, t.max_pivot_error_px, " px"));
  }
  if (wind) {
    const double cd_rel = wind->cd_fitted ? *wind->cd_fitted / wind->cd_true - 1 : NAN;
    out.push_back(at_most("C_d " + (wind->cd_fitted ? fmt("%.4f", *wind->cd_fitted) : "missing") +
                              " vs true " + fmt("%.4f", wind->cd_true) + ": |relative error|",
                          std::abs(cd_rel) * 100, 100 * t.max_cd_rel_error, " %"));
    for (const auto& e : wind->runs) {
      const double rel = e.ekf_mean_m_s ? *e.ekf_mean_m_s / e.truth_mean_m_s - 1 : NAN;
      out.push_back(at_most(e.run_id + " EKF last-" + fmt("%g", e.window_s) + " s mean " +
                                (e.ekf_mean_m_s ? fmt("%.4f", *e.ekf_mean_m_s) : "missing") +
                                " vs true " + fmt("%.4f", e.truth_mean_m_s) +
                                " m/s: |relative error|",
                            std::abs(rel) * 100, 100 * t.max_ekf_rel_error, " %"));
      // The target is the last 10 s; a summary over another window is not it.
      out.push_back({e.run_id + " EKF summary window", e.window_s, "= 10 s", e.window_s == 10});
    }
  }
  return out;
}

}  // namespace windbob::testing
