#include "pipeline/estimate/estimate_stage.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "pipeline/config/apparatus.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/estimate/rts_smoother.h"
#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/camera_pose.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::estimate {
namespace {

constexpr const char* kStage = "estimate";

}  // namespace

// Each method's settings as JSON, keyed by field name: those a run is tuned
// with. The floors for noise-free input (min_*) and the 3-D filter's initial
// position and velocity σ stay out of the freshness hash.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(EquilibriumOptions, measurement_noise_rad, still_duration_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DynamicOptions, window_half_width, acceleration_noise_rad_s2,
                                   still_duration_s, outlier_factor)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(EkfOptions, measurement_noise_rad, still_duration_s,
                                   wind_walk_m2_s3, accel_noise_rad2_s3, initial_wind_m_s,
                                   initial_wind_sigma_m_s, initial_theta_dot_sigma_rad_s,
                                   max_step_s, gate_sigma, gate_max_rejections)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Equilibrium3dOptions, position_noise_m, still_duration_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Ekf3dOptions, image_noise, still_duration_s, wind_walk_m2_s3,
                                   accel_noise_m2_s3, initial_wind_sigma_m_s, constraint_sigma_m,
                                   max_step_s)

nlohmann::json options_to_json(const EstimateOptions& o) {
  return {{"equilibrium", o.equilibrium},
          {"dynamic", o.dynamic},
          {"ekf", o.ekf},
          {"equilibrium_3d", o.equilibrium_3d},
          {"ekf_3d", o.ekf_3d}};
}

namespace {

std::optional<double> finite(double x) {
  return std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}

// What the rows of every series have: per frame the wind (speed), its σ and
// the residual, NaN stored as NULL.
template <class Series>
std::vector<store::EstimateRow> common_rows(const Series& s, const std::vector<double>& wind_m_s,
                                            const std::vector<double>& sigma_m_s,
                                            const std::vector<double>& residual) {
  std::vector<store::EstimateRow> rows(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    rows[k].frame = s.frame[k];
    rows[k].t_s = s.t_s[k];
    rows[k].wind_m_s = finite(wind_m_s[k]);
    rows[k].sigma_m_s = finite(sigma_m_s[k]);
    rows[k].residual = finite(residual[k]);
  }
  return rows;
}

std::vector<store::EstimateRow> rows_of(const WindSeries& s) {
  std::vector<store::EstimateRow> rows = common_rows(s, s.wind_m_s, s.sigma_m_s, s.residual);
  for (std::size_t k = 0; k < s.size(); ++k) rows[k].outlier = s.outlier[k] != 0;
  return rows;
}

std::vector<store::EstimateRow> rows_of(const WindVectorSeries& s) {
  std::vector<store::EstimateRow> rows =
      common_rows(s, s.speed_m_s, s.speed_sigma_m_s, s.residual_m);
  for (std::size_t k = 0; k < s.size(); ++k) {
    rows[k].wind_dir_deg = finite(s.dir_deg[k]);
    rows[k].dir_sigma_deg = finite(s.dir_sigma_deg[k]);
  }
  return rows;
}

}  // namespace

AngleHistory history_from_rows(const std::vector<store::KinematicsRow>& rows) {
  const double nan = std::nan("");
  AngleHistory h;
  for (const store::KinematicsRow& r : rows) {
    h.frame.push_back(r.frame);
    h.t_s.push_back(r.t_s);
    h.theta_rad.push_back(r.theta_rad.value_or(nan));
    h.theta_dot_rad_s.push_back(r.theta_dot_rad_s.value_or(nan));
    h.theta_ddot_rad_s2.push_back(r.theta_ddot_rad_s2.value_or(nan));
    h.sigma_theta_rad.push_back(r.sigma_theta_rad.value_or(nan));
  }
  return h;
}

RunEstimates estimate_run(const model::ParamsD& P, const AngleHistory& h,
                          const EstimateOptions& o) {
  RunEstimates r;
  r.equilibrium = estimate_equilibrium(P, h, o.equilibrium);
  r.dynamic = estimate_dynamic(P, h, o.dynamic);
  const EkfPass pass = run_ekf(P, h, o.ekf);
  r.measurement_noise_rad = pass.measurement_noise_rad;
  r.measurement_noise_source = pass.measurement_noise_source;
  r.measurement_noise_still_rad = pass.measurement_noise_still_rad;
  r.measurement_noise_moving_rad = pass.measurement_noise_moving_rad;
  r.ekf_frames_above_floor = pass.frames_above_floor;
  r.ekf_mean_nis = mean_nis(pass);
  // The frames mean_nis averages (its second half's measured ones), for the
  // χ² band of a consistent filter (summary/quality.h).
  for (std::size_t k = pass.steps.size() / 2; k < pass.steps.size(); ++k)
    r.ekf_nis_samples += pass.steps[k].measured ? 1 : 0;
  r.ekf = ekf_wind(h, pass);
  r.ekf_smoothed = smoothed_wind(h, rts_smooth(pass));
  return r;
}

namespace {

// One estimate series' row of the estimate table, before its options and counts.
store::EstimateInfo estimate_info(const std::string& run_id, const std::string& model,
                                  const std::string& method, std::int64_t stage_run_id,
                                  std::optional<std::int64_t> fit_id,
                                  const nlohmann::json& params_json) {
  store::EstimateInfo info;
  info.run_id = run_id;
  info.model = model;
  info.method = method;
  info.stage_run_id = stage_run_id;
  info.fit_id = fit_id;
  info.params_json = params_json.dump();
  return info;
}

// Writes one series with the settings it used and its counts; returns its
// outlier count.
std::int64_t write_series(const store::Database& db, store::EstimateInfo info,
                          const nlohmann::json& options,
                          const std::vector<store::EstimateRow>& rows) {
  info.options_json = options.dump();
  info.n_frames = static_cast<std::int64_t>(rows.size());
  for (const store::EstimateRow& r : rows) {
    info.n_estimates += r.wind_m_s.has_value();
    info.n_outliers += r.outlier;
  }
  store::replace_estimates(db, info, rows);
  return info.n_outliers;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

std::int64_t store_run_estimates(const store::Database& db, const std::string& run_id,
                                 const std::string& model, std::int64_t stage_run_id,
                                 std::optional<std::int64_t> fit_id,
                                 const nlohmann::json& params_json,
                                 const nlohmann::json& options_json, const RunEstimates& est) {
  // The EKF's series record what the filter measured beside the settings.
  nlohmann::json ekf_options = options_json;
  ekf_options["ekf"]["measurement_noise_used_rad"] = est.measurement_noise_rad;
  ekf_options["ekf"]["measurement_noise_source"] = est.measurement_noise_source;
  // The candidates it was chosen from: the still ball's, the moving ball's.
  for (const auto& [key, v] :
       {std::pair{"measurement_noise_still_rad", est.measurement_noise_still_rad},
        std::pair{"measurement_noise_moving_rad", est.measurement_noise_moving_rad}})
    ekf_options["ekf"][key] = finite_or_null(v);
  ekf_options["ekf"]["mean_nis"] = finite_or_null(est.ekf_mean_nis);
  ekf_options["ekf"]["nis_samples"] = est.ekf_nis_samples;
  ekf_options["ekf"]["frames_above_floor"] = est.ekf_frames_above_floor;
  std::int64_t n_outliers_dynamic = 0;
  for (const WindSeries* s : {&est.equilibrium, &est.dynamic, &est.ekf, &est.ekf_smoothed}) {
    const bool ekf = s->method == "ekf" || s->method == "ekf_smoothed";
    const std::int64_t n_outliers =
        write_series(db, estimate_info(run_id, model, s->method, stage_run_id, fit_id, params_json),
                     ekf ? ekf_options : options_json, rows_of(*s));
    if (s->method == "dynamic") n_outliers_dynamic = n_outliers;
  }
  return n_outliers_dynamic;
}

std::optional<PositionHistory> positions_from_rows(const std::vector<store::KinematicsRow>& rows,
                                                   const Eigen::Vector3d& camera_centre_m) {
  const double nan = std::nan("");
  PositionHistory h;
  h.camera_centre_m = camera_centre_m;
  bool any = false;
  for (const store::KinematicsRow& r : rows) {
    h.frame.push_back(r.frame);
    h.t_s.push_back(r.t_s);
    const bool has = r.x_m && r.y_m && r.z_m;
    h.p_m.push_back(has ? Eigen::Vector3d(*r.x_m, *r.y_m, *r.z_m) : Eigen::Vector3d::Constant(nan));
    any = any || has;
  }
  if (!any) return std::nullopt;
  return h;
}

RunEstimates3d estimate_run_3d(const model::ParamsD& P, const PositionHistory& h,
                               const EstimateOptions& o) {
  RunEstimates3d r;
  r.equilibrium_3d = estimate_equilibrium_3d(P, h, o.equilibrium_3d);
  const Ekf3dPass pass = run_ekf_3d(P, h, o.ekf_3d);
  r.ekf_3d = ekf_3d_wind(h, pass);
  r.ekf_3d_smoothed = smoothed_wind_3d(h, pass);
  r.image_noise = pass.image_noise;
  r.image_noise_source = pass.image_noise_source;
  r.mean_nis = pass.mean_nis;
  return r;
}

void store_run_estimates_3d(const store::Database& db, const std::string& run_id,
                            const std::string& model, std::int64_t stage_run_id,
                            std::optional<std::int64_t> fit_id, const nlohmann::json& params_json,
                            const nlohmann::json& options_json, const RunEstimates3d& est) {
  // The EKF's series record what the filter measured beside the settings.
  nlohmann::json ekf_options = options_json;
  ekf_options["ekf_3d"]["image_noise_used"] = est.image_noise;
  ekf_options["ekf_3d"]["image_noise_source"] = est.image_noise_source;
  ekf_options["ekf_3d"]["mean_nis"] = finite_or_null(est.mean_nis);
  for (const WindVectorSeries* s : {&est.equilibrium_3d, &est.ekf_3d, &est.ekf_3d_smoothed}) {
    const bool ekf = s->method == "ekf_3d" || s->method == "ekf_3d_smoothed";
    write_series(db, estimate_info(run_id, model, s->method, stage_run_id, fit_id, params_json),
                 ekf ? ekf_options : options_json, rows_of(*s));
  }
}

model::ParamsD estimation_params(const store::Database& db,
                                 const std::optional<double>& drag_coefficient,
                                 std::optional<std::int64_t>* fit_id) {
  fit_id->reset();
  if (drag_coefficient) {
    const auto campaign = store::get_campaign(db);
    if (!campaign) throw std::runtime_error(db.path() + ": no campaign in the store");
    model::ParamsD P =
        campaign::params_from_manifest(campaign->manifest_json, campaign->manifest_path);
    P.drag_coefficient = *drag_coefficient;
    return P;
  }
  const auto fit = store::latest_fit(db, "base");
  if (!fit)
    throw std::runtime_error(db.path() +
                             ": no model fit in the store; run windbob-fit first (or give --cd)");
  const nlohmann::json doc = nlohmann::json::parse(fit->params_json);
  *fit_id = fit->fit_id;
  return model::params_from_json(
      JsonReader(doc, db.path() + " (fit " + std::to_string(fit->fit_id) + ")"));
}

namespace {

// One wind run through every method, stored under the base model as the work
// of `record`; returns the line for the log.
std::string estimate_and_store(const store::Database& db, const std::string& run_id,
                               const model::ParamsD& P, const EstimateOptions& methods,
                               std::optional<std::int64_t> fit_id,
                               const nlohmann::json& params_json,
                               const nlohmann::json& options_json,
                               const store::StageRecord& record) {
  const auto started = std::chrono::steady_clock::now();
  const std::vector<store::KinematicsRow> kin_rows = store::get_kinematics(db, run_id);
  const AngleHistory h = history_from_rows(kin_rows);
  if (h.size() == 0)
    throw std::runtime_error("run '" + run_id +
                             "' has no kinematics rows; run windbob-kinematics first");
  const RunEstimates est = estimate_run(P, h, methods);
  std::optional<RunEstimates3d> est_3d;
  if (const auto pose = store::get_camera_pose(db, run_id))
    if (const auto positions =
            positions_from_rows(kin_rows, Eigen::Vector3d(pose->camera_x_m, pose->camera_y_m,
                                                          pose->camera_z_m)))
      est_3d = estimate_run_3d(P, *positions, methods);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::string message;
  record.commit([&] {
    const std::int64_t n_outliers_dynamic =
        store_run_estimates(db, run_id, store::kBaseModel, record.id(), fit_id, params_json,
                            options_json, est);
    if (est_3d)
      store_run_estimates_3d(db, run_id, store::kBaseModel, record.id(), fit_id, params_json,
                             options_json, *est_3d);
    // The last EKF value as a one-line sign of life for the log.
    message = fmt::format(
        "{} frames, EKF ends at {:.3f} ± {:.3f} m/s (angle noise {:.4f}° from {}, mean NIS "
        "{:.2f}), {} dynamic outliers",
        h.size(), est.ekf.wind_m_s.back(), est.ekf.sigma_m_s.back(),
        est.measurement_noise_rad * 180 / std::numbers::pi, est.measurement_noise_source,
        est.ekf_mean_nis, static_cast<long long>(n_outliers_dynamic));
    if (est_3d && !est_3d->ekf_3d.speed_m_s.empty()) {
      message += fmt::format("; EKF 3-D ends at {:.3f} m/s towards {:.2f}° (mean NIS {:.2f})",
                             est_3d->ekf_3d.speed_m_s.back(), est_3d->ekf_3d.dir_deg.back(),
                             est_3d->mean_nis);
    }
    return store::StageDone{message,
                            seconds > 0 ? std::optional<double>(h.size() / seconds) : std::nullopt};
  });
  return message;
}

}  // namespace

std::vector<RunOutcome> run_estimate_stage(const store::Database& db,
                                           const EstimateStageOptions& o) {
  std::optional<std::int64_t> fit_id;
  const model::ParamsD P = estimation_params(db, o.drag_coefficient, &fit_id);
  const nlohmann::json params_json = model::params_to_json(P);
  const nlohmann::json options_json = options_to_json(o.methods);

  const std::vector<store::RunRecord> runs = store::list_wind_runs(db, o.run_ids);

  std::vector<RunOutcome> outcomes;
  for (const store::RunRecord& run : runs) {
    const auto kin = store::latest_ok_stage_run(db, "kinematics", run.run_id);
    const nlohmann::json inputs = {{"params", params_json},
                                   {"fit_id", fit_id ? *fit_id : -1},
                                   {"options", options_json},
                                   {"kinematics_stage_run", kin ? kin->stage_run_id : -1}};
    const store::StageKey key{kStage, run.run_id, params_hash(inputs)};
    // Without a recorded kinematics run the input cannot be traced: always redo.
    if (!o.force && kin && store::is_fresh(db, key)) {
      outcomes.push_back({run.run_id, RunOutcome::Status::kSkipped, "fresh (inputs unchanged)"});
      continue;
    }
    const store::StageRecord record(db, key);
    try {
      const std::string message = record.run([&](const store::StageRecord& r) {
        return estimate_and_store(db, run.run_id, P, o.methods, fit_id, params_json, options_json,
                                  r);
      });
      outcomes.push_back({run.run_id, RunOutcome::Status::kOk, message});
    } catch (const std::exception& e) {
      // Recorded as a failed stage run; the other runs go on.
      outcomes.push_back({run.run_id, RunOutcome::Status::kFailed, e.what()});
    }
  }
  return outcomes;
}

StageResult run_estimate(const store::Database& db, const std::string& run_id,
                         const EstimateStageOptions& options) {
  EstimateStageOptions one = options;
  one.run_ids = {run_id};
  StageResult r;
  for (const RunOutcome& out : run_estimate_stage(db, one)) {
    if (out.status == RunOutcome::Status::kFailed) throw std::runtime_error(out.message);
    r.skipped = out.status == RunOutcome::Status::kSkipped;
    r.message = out.message;
  }
  return r;
}

}  // namespace windbob::estimate
