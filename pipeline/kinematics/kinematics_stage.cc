#include "pipeline/kinematics/kinematics_stage.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/core/units.h"
#include "pipeline/kinematics/camera_geometry.h"
#include "pipeline/kinematics/lens_undistortion.h"
#include "pipeline/kinematics/run_kinematics.h"
#include "pipeline/store/camera_pose.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::kinematics {

namespace {
std::optional<double> finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

RunTrack load_track(const store::Database& db, const store::RunRecord& run) {
  RunTrack t;
  t.run_id = run.run_id;
  t.kind = run.kind;
  for (const auto& d : store::tracked_balls(db, run.run_id)) {
    BallSample s;
    s.frame = d.frame;
    s.t_s = d.t_s;
    s.seen = d.status == "ok" && d.cx_px && d.cy_px;
    if (s.seen) {
      s.x_px = *d.cx_px;
      s.y_px = *d.cy_px;
      s.radius_px = d.radius_px.value_or(0);
      s.sigma_px = d.sigma_px.value_or(0);
    }
    t.samples.push_back(s);
  }
  return t;
}

nlohmann::json options_json(const KinematicsStageOptions& o) {
  return {{"method", signal::to_string(o.filter.method)},
          {"cutoff_hz", o.filter.cutoff_hz},
          {"order_n", 2},
          {"min_segment_samples", o.filter.min_segment_samples},
          {"zero_phase_pad_samples", o.filter.zero_phase_pad_samples},
          {"still",
           {{"seed_window_s", o.still.seed_window_s},
            {"min_tolerance_px", o.still.min_tolerance_px},
            {"noise_multiple", o.still.noise_multiple},
            {"max_noise_px", o.still.max_noise_px},
            {"min_still_s", o.still.min_still_s},
            {"trim_end_s", o.still.trim_end_s}}}};
}
}  // namespace

KinematicsStageOutcome run_kinematics_stage(const store::Database& db, const std::string& run_id,
                                            const KinematicsStageOptions& options) {
  const auto campaign_row = store::get_campaign(db);
  if (!campaign_row)
    throw std::runtime_error(db.path() + ": no campaign in the store (run `windbob run` first)");
  const campaign::Manifest manifest =
      campaign::manifest_from_json(nlohmann::json::parse(campaign_row->manifest_json),
                                   campaign_row->manifest_path, {.require_files = false});
  const auto runs = store::list_runs(db);
  const auto this_run = store::get_run(db, run_id);
  if (!this_run) throw std::runtime_error(db.path() + ": no run '" + run_id + "' in the store");

  CameraSettings camera;
  if (manifest.camera.pivot_px)
    camera.pivot_px =
        Eigen::Vector2d((*manifest.camera.pivot_px)[0], (*manifest.camera.pivot_px)[1]);
  // The lens: a calibration file, or distortion typed in beside focal_px.
  std::optional<campaign::CameraCalibration> lens_camera = manifest.camera.calibration;
  std::string lens_source = lens_camera ? "calibration_file" : "";
  camera.length_m = manifest.apparatus.length_m();
  camera.ball_radius_m = 0.5 * manifest.apparatus.ball_diameter_m;
  camera.ball_radius_sigma_m = 0.5 * manifest.apparatus.ball_diameter_sigma_m();
  camera.length_sigma_m =
      std::hypot(manifest.apparatus.string_length_sigma_m(), camera.ball_radius_sigma_m);
  camera.still = options.still;
  std::string principal_source;
  if (manifest.camera.focal_px) {
    Intrinsics k;
    k.focal_px = *manifest.camera.focal_px;
    if (manifest.camera.principal_px) {
      k.principal_px = {(*manifest.camera.principal_px)[0], (*manifest.camera.principal_px)[1]};
      principal_source = "manifest";
    } else {
      if (this_run->video && this_run->video->width > 0 && this_run->video->height > 0) {
        // Pixel centres at integers: the centre of a W-pixel row is (W − 1)/2.
        k.principal_px = {(this_run->video->width - 1) / 2.0, (this_run->video->height - 1) / 2.0};
        principal_source = "image_centre";
      }
    }
    if (!principal_source.empty()) camera.intrinsics = k;
    if (manifest.camera.distortion && camera.intrinsics) {
      campaign::CameraCalibration c;
      c.fx_px = c.fy_px = k.focal_px;
      c.cx_px = k.principal_px.x();
      c.cy_px = k.principal_px.y();
      c.distortion.assign(manifest.camera.distortion->begin(), manifest.camera.distortion->end());
      lens_camera = c;
      lens_source = "manifest";
    }
  }
  std::optional<LensUndistortion> lens;
  if (lens_camera) {
    lens.emplace(*lens_camera);
    camera.intrinsics = lens->ideal();
    if (lens_source == "calibration_file") principal_source = "calibration_file";
  }

  // Inputs: options, camera and length, and every run's newest track.
  nlohmann::json inputs = options_json(options);
  inputs["length_m"] = camera.length_m;
  inputs["ball_radius_m"] = camera.ball_radius_m;
  inputs["ball_radius_sigma_m"] = camera.ball_radius_sigma_m;
  inputs["length_sigma_m"] = camera.length_sigma_m;
  inputs["pivot_px"] = manifest.camera.pivot_px ? nlohmann::json(*manifest.camera.pivot_px)
                                                : nlohmann::json(nullptr);
  // The focal length as given, the principal point as resolved (null until the
  // image size is known): a manifest gaining focal_px is never "fresh".
  inputs["lens"] = nullptr;
  if (lens_camera)
    inputs["lens"] = {
        {"source", lens_source},
        {"k", {lens_camera->fx_px, lens_camera->fy_px, lens_camera->cx_px, lens_camera->cy_px}},
        {"distortion", lens_camera->distortion},
        {"fisheye", lens_camera->fisheye},
        {"image_px", {lens_camera->image_width_px, lens_camera->image_height_px}}};
  inputs["intrinsics"] =
      manifest.camera.focal_px
          ? nlohmann::json{{"focal_px", *manifest.camera.focal_px},
                           {"principal_px",
                            camera.intrinsics ? nlohmann::json{camera.intrinsics->principal_px.x(),
                                                               camera.intrinsics->principal_px.y()}
                                              : nlohmann::json(nullptr)}}
          : nlohmann::json(nullptr);
  std::optional<std::int64_t> own_track;
  for (const auto& r : runs) {
    const auto t = store::latest_ok_stage_run(db, kTrackStage, r.run_id);
    inputs["tracks"][r.run_id] = {{"kind", r.kind}, {"stage_run", t ? t->stage_run_id : -1}};
    if (r.run_id == run_id && t) own_track = t->stage_run_id;
  }
  const store::StageKey key{kKinematicsStage, run_id, params_hash(inputs)};

  KinematicsStageOutcome out;
  if (!options.force && store::is_fresh(db, key)) {
    out.skipped = true;
    out.frames = static_cast<std::int64_t>(store::get_kinematics(db, run_id).size());
    out.message = "fresh, skipped";
    return out;
  }

  const auto start = std::chrono::steady_clock::now();
  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    if (!own_track)
      throw std::runtime_error("run '" + run_id + "' has no successful track (run windbob-track)");
    if (!manifest.camera.calibration_file.empty() && !manifest.camera.calibration)
      throw InputError(manifest.camera.calibration_file, "",
                       "calibration file not found (camera.calibration_file of " +
                           campaign_row->manifest_path + ")");
    if (lens_camera && lens_camera->image_width_px > 0 && this_run->video &&
        this_run->video->width > 0 &&
        (this_run->video->width != lens_camera->image_width_px ||
         this_run->video->height != lens_camera->image_height_px))
      throw InputError(manifest.camera.calibration_file, "image_width",
                       "calibrated at " + std::to_string(lens_camera->image_width_px) + "×" +
                           std::to_string(lens_camera->image_height_px) + " but run '" + run_id +
                           "' is " + std::to_string(this_run->video->width) + "×" +
                           std::to_string(this_run->video->height) +
                           ": calibrate at the resolution the runs are filmed at");
    if (manifest.camera.focal_px && !camera.intrinsics)
      throw std::runtime_error("run '" + run_id +
                               "': the manifest gives camera.focal_px but no principal_px, and "
                               "the image size is unknown (run windbob-decode first)");
    std::vector<RunTrack> tracks;
    const RunTrack* own = nullptr;
    for (const auto& r : runs)
      if (inputs["tracks"][r.run_id]["stage_run"].get<std::int64_t>() >= 0)
        tracks.push_back(load_track(db, r));
    // Lens first: every later step sees ideal pinhole pixels (lens_undistortion.h).
    if (lens) {
      for (auto& t : tracks) lens->undistort_track(t);
      if (camera.pivot_px) camera.pivot_px = lens->undistort(*camera.pivot_px);
    }
    for (const auto& t : tracks)
      if (t.run_id == run_id) own = &t;
    const CameraGeometry geometry = camera_geometry(tracks, camera);
    const RunKinematics k = run_kinematics(*own, geometry, camera, options.filter);

    store::ReferenceRecord ref;
    ref.rest_x_px = k.reference.rest_px.x();
    ref.rest_y_px = k.reference.rest_px.y();
    ref.rest_radius_px = k.reference.rest_radius_px;
    ref.pivot_x_px = k.reference.pivot_px.x();
    ref.pivot_y_px = k.reference.pivot_px.y();
    ref.pivot_source = geometry.pivot_source;
    if (geometry.pivot_fit) {
      const PivotFit& f = *geometry.pivot_fit;
      ref.pivot_fit_rms_px = f.circle.rms_px;
      ref.pivot_sigma_x_px = f.pivot_sigma_x_px();
      ref.pivot_sigma_y_px = f.pivot_sigma_y_px();
      ref.pivot_cov_xy_px2 = f.pivot_cov_px2(0, 1);
    }
    ref.theta_scale_sigma = k.reference.theta_scale_sigma;
    const auto& check = k.reference.camera_check;
    if (check && check->moved) {
      ref.camera_shift_x_px = check->shift_px.x();
      ref.camera_shift_y_px = check->shift_px.y();
    }
    ref.length_px = k.reference.length_px;
    ref.downwind_sign = geometry.downwind_sign;
    ref.pixels_per_m = k.reference.pixels_per_m;

    std::vector<store::KinematicsRow> rows;
    rows.reserve(k.samples.size());
    std::int64_t n_theta = 0;
    for (const auto& s : k.samples) {
      rows.push_back({s.frame, s.t_s, finite(s.theta_rad), finite(s.theta_dot_rad_s),
                      finite(s.theta_ddot_rad_s2), finite(s.phi_rad), finite(s.p_m.x()),
                      finite(s.p_m.y()), finite(s.p_m.z()), finite(s.sigma_theta_rad)});
      n_theta += std::isfinite(s.theta_rad);
    }
    nlohmann::json params = options_json(options);
    params["sample_rate_hz"] = k.sample_rate_hz;
    params["rest_source"] = k.reference.rest_source;
    params["vertical_source"] = geometry.vertical_source;
    params["downwind_source"] = geometry.downwind_source;
    if (camera.intrinsics) {
      params["perspective"] = {{"focal_px", camera.intrinsics->focal_px},
                               {"principal_px",
                                {camera.intrinsics->principal_px.x(),
                                 camera.intrinsics->principal_px.y()}},
                               {"principal_source", principal_source},
                               {"pivot_depth_m", *k.reference.pivot_depth_m},
                               {"n_grazing", k.n_grazing}};
    } else {
      params["perspective"] = nullptr;
    }
    // With a lens, the reference's pixels (pivot, rest) are ideal pinhole
    // pixels like the angles' inputs; the detection table keeps the raw centres.
    params["lens"] = inputs["lens"];
    if (lens) params["lens"]["pixels"] = "undistorted";
    if (geometry.pivot_fit) {
      const PivotFit& f = *geometry.pivot_fit;
      params["pivot_fit"] = {
          {"rms_px", f.circle.rms_px},
          {"arc_deg", f.circle.arc_deg},
          {"n_points", f.circle.n_points},
          {"radius_px", f.circle.radius_px},
          {"radius_sigma_px", f.radius_sigma_px},
          {"point_sigma_px", f.point_sigma_px},
          {"weight_sigma_px", f.weight_sigma_px},
          {"pivot_cov_px2", {f.pivot_cov_px2(0, 0), f.pivot_cov_px2(0, 1), f.pivot_cov_px2(1, 1)}},
          {"radius_prior_px",
           f.prior ? nlohmann::json(f.prior->radius_px) : nlohmann::json(nullptr)},
          {"radius_prior_sigma_px",
           f.prior ? nlohmann::json(f.prior->sigma_px) : nlohmann::json(nullptr)},
          {"arc_radius_px",
           f.arc_radius_px ? nlohmann::json(*f.arc_radius_px) : nlohmann::json(nullptr)},
          {"arc_radius_sigma_px", f.arc_radius_sigma_px ? nlohmann::json(*f.arc_radius_sigma_px)
                                                        : nlohmann::json(nullptr)},
          {"solver", f.circle.solver_report}};
    }
    if (check)
      params["camera_check"] = {{"radial_px", check->radial_px},
                                {"tangential_px", check->tangential_px},
                                {"tolerance_px", check->tolerance_px},
                                {"moved", check->moved}};
    std::optional<store::CameraPoseRecord> pose_row;
    if (geometry.pose) {
      const CameraPose& p = *geometry.pose;
      store::CameraPoseRecord r;
      r.pan_deg = p.pan_rad * kDegPerRad;
      r.tilt_deg = p.tilt_rad * kDegPerRad;
      r.pivot_depth_m = p.pivot_depth_m;
      r.pan_sigma_deg = p.pan_sigma_rad * kDegPerRad;
      r.tilt_sigma_deg = p.tilt_sigma_rad * kDegPerRad;
      r.pivot_depth_sigma_m = p.pivot_depth_sigma_m;
      r.rms_px = p.rms_px;
      r.n_points = p.n_points;
      pose_row = r;
      params["pose"] = {{"solver", p.solver_report},
                        {"rms_px", p.rms_px},
                        {"n_points", p.n_points}};
    } else if (camera.intrinsics) {
      store::CameraPoseRecord r;
      r.source = "square";
      r.pivot_depth_m = *k.reference.pivot_depth_m;
      pose_row = r;
      params["pose"] = {{"note", geometry.pose_note}};
    }
    if (pose_row) {
      const Eigen::Vector3d& c = *k.reference.camera_centre_m;
      pose_row->camera_x_m = c.x();
      pose_row->camera_y_m = c.y();
      pose_row->camera_z_m = c.z();
    }
    store::KinematicsFilterRecord filter{signal::to_string(options.filter.method),
                                         options.filter.cutoff_hz, 2, params.dump()};

    out.frames = static_cast<std::int64_t>(rows.size());
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.frames_per_s = out.seconds > 0 ? out.frames / out.seconds : 0;
    out.message = fmt::format(
        "{} frames, θ on {}; pivot ({:.2f}, {:.2f}) px from {}, rest "
        "from {}, downwind {:+} ({}), {:.1f} px/m",
        static_cast<long long>(out.frames), static_cast<long long>(n_theta), ref.pivot_x_px,
        ref.pivot_y_px, ref.pivot_source, k.reference.rest_source, ref.downwind_sign,
        geometry.downwind_source, *ref.pixels_per_m);
    if (geometry.pivot_fit) {
      const PivotFit& f = *geometry.pivot_fit;
      out.message += fmt::format(" (σ {:.2f}, {:.2f} px; arc {:.1f}°, radius {:.1f} ± {:.1f} px{})",
                                 f.pivot_sigma_x_px(), f.pivot_sigma_y_px(), f.circle.arc_deg,
                                 f.circle.radius_px, f.radius_sigma_px,
                                 f.prior ? ", with the ball's size" : "");
    }
    if (geometry.pivot_fit && geometry.pivot_fit->prior_tension_sigmas() > 3) {
      const PivotFit& f = *geometry.pivot_fit;
      const std::string line = fmt::format(
          "the arc alone gives a radius of {:.1f} ± {:.1f} px, the ball's size {:.1f} ± {:.1f} "
          "px ({:.1f}σ apart): check apparatus.ball_diameter_m and string_length_m, or "
          "give camera.pivot_px",
          *f.arc_radius_px, *f.arc_radius_sigma_px, f.prior->radius_px, f.prior->sigma_px,
          f.prior_tension_sigmas());
      out.message += "; warning: " + line;
      spdlog::warn("run {}: {}", run_id, line);
    }
    if (check && check->moved) {
      out.message += "; warning: " + check->message;
      spdlog::warn("run {}: {}", run_id, check->message);
    }
    if (camera.intrinsics) {
      out.message += fmt::format(
          "; perspective: f {:.1f} px, principal ({:.1f}, {:.1f}) px from {}, pivot depth "
          "{:.3f} m, θ = θ_xz and φ from the ray–sphere solve",
          camera.intrinsics->focal_px, camera.intrinsics->principal_px.x(),
          camera.intrinsics->principal_px.y(), principal_source, *k.reference.pivot_depth_m);
      if (geometry.pose) {
        const CameraPose& p = *geometry.pose;
        out.message += fmt::format(
            "; camera pose from the free swing: pan {:.2f} ± {:.2f}°, tilt {:.2f} ± {:.2f}°, "
            "pivot depth {:.4f} ± {:.4f} m ({:.2f} px rms)",
            p.pan_rad * kDegPerRad, p.pan_sigma_rad * kDegPerRad, p.tilt_rad * kDegPerRad,
            p.tilt_sigma_rad * kDegPerRad, p.pivot_depth_m, p.pivot_depth_sigma_m, p.rms_px);
      } else if (!geometry.pose_note.empty()) {
        out.message += "; " + geometry.pose_note;
      }
      if (k.n_grazing > 0)
        out.message += ", " + std::to_string(k.n_grazing) + " ray(s) missed the sphere";
      if (lens) out.message += "; ball centres undistorted with the lens from " + lens_source;
    } else {
      out.message +=
          "; no camera intrinsics (camera.focal_px): θ is the image angle about the pivot, "
          "not corrected for perspective, and φ is not measured";
    }

    record.commit([&] {
      store::put_reference(db, run_id, ref);
      store::replace_kinematics(db, run_id, rows);
      store::put_kinematics_filter(db, run_id, filter);
      store::put_camera_pose(db, run_id, pose_row);
      return store::StageDone{out.message, out.frames_per_s};
    });
    return out;
  });
}

}  // namespace windbob::kinematics
