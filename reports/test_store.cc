#include "reports/test_store.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pipeline/estimate/estimate_stage.h"
#include "pipeline/fit/fit_stage.h"
#include "pipeline/model/pendulum.h"
#include "pipeline/model/simulator.h"
#include "pipeline/store/report_queries.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/summary/summarize_stage.h"

namespace windbob::reports::testing {

namespace {

using store::Cell;

}  // namespace

double true_wind_m_s(double throttle_pct) { return 1.35 + (throttle_pct - 20) * 0.107; }

namespace {

std::string run_id_of(double throttle) { return fmt::format("t{:02.0f}", throttle); }

void add_run(const store::Database& db, const TestCampaign& spec, const std::string& run_id,
             double throttle_pct, std::mt19937& rng) {
  const bool wind_run = throttle_pct > 0;
  const double wind_m_s = wind_run ? true_wind_m_s(throttle_pct) : 0.0;
  const model::ParamsD& P = spec.truth;
  store::RunRecord rec;
  rec.run_id = run_id;
  rec.kind = wind_run ? "wind" : "free_swing";
  if (wind_run) {
    rec.throttle_pct = throttle_pct;
    rec.anemometer_m_s = wind_m_s;
  }
  rec.video_path = "/nonexistent/" + run_id + ".mp4";
  store::put_run(db, rec);

  const auto wind = wind_run
                        ? model::ramped_wind({wind_m_s, 0}, spec.wind_start_s, spec.wind_ramp_s)
                        : model::constant_wind({0, 0});
  const double theta0 = wind_run ? 0.0 : 84.0 * M_PI / 180;
  const auto samples =
      model::simulate(P, wind, model::state_from_spherical(P.length_m, theta0, 0, 0, 0),
                      spec.duration_s, 1.0 / spec.fps);
  const int n = static_cast<int>(samples.size());
  store::VideoInfo info{spec.fps, 1920, 1080, n, n / spec.fps, "h264", "test"};
  store::set_video_info(db, run_id, info);

  std::normal_distribution<double> px_noise(0, spec.pixel_noise_px),
      th_noise(0, spec.theta_noise_rad);
  std::vector<store::FrameTime> frames;
  store::TableDump det{"detection",
                       {"run_id", "frame", "t_s", "cx_px", "cy_px", "radius_px", "score", "status"},
                       {}};
  store::TableDump kin{"kinematics",
                       {"run_id", "frame", "t_s", "theta_rad", "theta_dot_rad_s",
                        "theta_ddot_rad_s2", "phi_rad"},
                       {}};
  for (int k = 0; k < n; ++k) {
    const auto& s = samples[k];
    const double t = s.t_s;
    frames.push_back({k, k, t});
    const double x = s.p_m.x(), z = s.p_m.z();
    const double theta = std::atan2(x, -z);
    const double theta_dot = (-z * s.v_m_s.x() + x * s.v_m_s.z()) / (x * x + z * z);
    const bool lost = spec.lost_every_n_frames > 0 &&
                      k % spec.lost_every_n_frames == spec.lost_every_n_frames - 1;
    if (lost) {
      det.rows.push_back(
          {run_id, std::int64_t{k}, t, Cell{}, Cell{}, Cell{}, Cell{}, std::string("lost")});
    } else {
      det.rows.push_back({run_id, std::int64_t{k}, t, kPivotX_px + x * kPixelsPerM + px_noise(rng),
                          kPivotY_px - z * kPixelsPerM + px_noise(rng), 20.0 + px_noise(rng) * 0.1,
                          0.98, std::string("ok")});
    }
    if (spec.kinematics) {
      const double theta_ddot = model::planar_theta_ddot(P, theta, theta_dot, wind(t).x());
      if (lost)
        kin.rows.push_back({run_id, std::int64_t{k}, t, Cell{}, Cell{}, Cell{}, Cell{}});
      else
        kin.rows.push_back(
            {run_id, std::int64_t{k}, t, theta + th_noise(rng), theta_dot, theta_ddot, 0.0});
    }
  }
  store::replace_frames(db, run_id, frames);
  store::insert_rows(db, det);
  const double length_px = P.length_m * kPixelsPerM;
  store::insert_rows(
      db, {"reference",
           {"run_id", "rest_x_px", "rest_y_px", "rest_radius_px", "pivot_x_px", "pivot_y_px",
            "pivot_source", "pivot_fit_rms_px", "length_px", "downwind_sign", "pixels_per_m"},
           {{run_id, kPivotX_px, kPivotY_px + length_px, 20.0, kPivotX_px, kPivotY_px,
             std::string("manifest"), Cell{}, length_px, std::int64_t{1}, kPixelsPerM}}});
  const char* stages[] = {"decode", "track", "kinematics"};
  for (const char* stage : stages) {
    if (!spec.kinematics && std::string(stage) == "kinematics") break;
    const auto id = store::begin_stage_run(db, stage, run_id, "hash", "test");
    store::finish_stage_run(db, id, "ok", "", 1000.0);
  }
  if (spec.kinematics) {
    store::insert_rows(db, kin);
    store::insert_rows(db, {"kinematics_filter",
                            {"run_id", "method", "cutoff_hz", "order_n", "params_json"},
                            {{run_id, std::string("model truth (test store)"), Cell{}, Cell{},
                              std::string("{}")}}});
  }
}

}  // namespace

void build_test_store(const std::string& path, const TestCampaign& spec) {
  const store::Database db = store::Database::open(path);
  std::mt19937 rng(spec.seed);
  nlohmann::json runs = nlohmann::json::array();
  if (spec.free_swing)
    runs.push_back({{"id", "free"}, {"kind", "free_swing"}, {"video", "free.mp4"}});
  for (double thr : spec.throttles_pct)
    runs.push_back({{"id", run_id_of(thr)},
                    {"kind", "wind"},
                    {"throttle_pct", thr},
                    {"video", run_id_of(thr) + ".mp4"},
                    {"anemometer_m_s", true_wind_m_s(thr)}});
  const nlohmann::json manifest = {{"campaign", "report-test"},
                                   {"apparatus",
                                    {{"ball_mass_kg", spec.truth.ball_mass_kg},
                                     {"ball_diameter_m", spec.truth.ball_diameter_m},
                                     {"string_length_m",
                                      spec.truth.length_m - spec.truth.ball_diameter_m / 2},
                                     {"air_density_kg_m3", spec.truth.air_density_kg_m3}}},
                                   {"camera", {{"pivot_px", {kPivotX_px, kPivotY_px}}}},
                                   {"runs", runs}};
  store::Transaction tx(db);
  store::put_campaign(db, {"report-test", "/nonexistent/manifest.json", manifest.dump(2), ""});
  if (spec.free_swing) add_run(db, spec, "free", 0, rng);
  for (double thr : spec.throttles_pct) add_run(db, spec, run_id_of(thr), thr, rng);
  tx.commit();
  if (!spec.run_model_stages || !spec.kinematics) return;
  if (spec.free_swing) fit::run_fit_stage(db, {});
  estimate::EstimateStageOptions eo;
  if (!spec.free_swing) eo.drag_coefficient = spec.truth.drag_coefficient;
  for (const auto& o : estimate::run_estimate_stage(db, eo))
    if (o.status == estimate::RunOutcome::Status::kFailed)
      throw std::runtime_error("test store: estimating " + o.run_id + ": " + o.message);
  estimate::run_summarize_stage(db, {});
}

}  // namespace windbob::reports::testing
