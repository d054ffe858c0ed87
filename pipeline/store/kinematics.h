#pragma once
// Typed access to what windbob-kinematics reads and writes (schema 002): the
// ball detections it starts from, each run's camera reference (rest, pivot,
// downwind, scale), its angle history and how the derivatives were filtered.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

// A detection row as kinematics needs it: centre and radius only when status is
// 'ok' (the tracker never invents a ball).
struct TrackedBall {
  std::int64_t frame = 0;
  double t_s = 0;
  std::string status;
  std::optional<double> cx_px, cy_px, radius_px;
  std::optional<double> sigma_px;  // the centre's 1σ from the tracker, where it gave one
};
std::vector<TrackedBall> tracked_balls(const Database& db, const std::string& run_id);

struct ReferenceRecord {
  double rest_x_px = 0, rest_y_px = 0;
  std::optional<double> rest_radius_px;
  double pivot_x_px = 0, pivot_y_px = 0;
  std::string pivot_source;  // manifest | fit
  std::optional<double> pivot_fit_rms_px;
  std::optional<double> length_px;
  int downwind_sign = 1;
  std::optional<double> pixels_per_m;
  // A fitted pivot's 1σ and covariance (px, px²); nothing for a manifest pivot.
  std::optional<double> pivot_sigma_x_px, pivot_sigma_y_px, pivot_cov_xy_px2;
  // The camera moved before this run: the shift applied to the campaign's pivot.
  std::optional<double> camera_shift_x_px, camera_shift_y_px;
  std::optional<double> theta_scale_sigma;  // relative 1σ of θ from the pivot's σ
};
void put_reference(const Database& db, const std::string& run_id, const ReferenceRecord& r);
std::optional<ReferenceRecord> get_reference(const Database& db, const std::string& run_id);

// NULL columns (nullopt) where there is no value: unseen frames, gaps.
struct KinematicsRow {
  std::int64_t frame = 0;
  double t_s = 0;
  std::optional<double> theta_rad, theta_dot_rad_s, theta_ddot_rad_s2, phi_rad;
  // Schema 012: the ball's centre in the pivot frame (with camera intrinsics).
  std::optional<double> x_m, y_m, z_m;
  // Schema 014: θ's 1σ from the centre's and the pivot's.
  std::optional<double> sigma_theta_rad;
};
// Replaces a run's whole angle history (call inside the stage's transaction).
void replace_kinematics(const Database& db, const std::string& run_id,
                        const std::vector<KinematicsRow>& rows);
std::vector<KinematicsRow> get_kinematics(const Database& db, const std::string& run_id);

struct KinematicsFilterRecord {
  std::string method;
  std::optional<double> cutoff_hz;
  std::optional<int> order_n;
  std::string params_json;
};
void put_kinematics_filter(const Database& db, const std::string& run_id,
                           const KinematicsFilterRecord& f);
std::optional<KinematicsFilterRecord> get_kinematics_filter(const Database& db,
                                                            const std::string& run_id);

}  // namespace windbob::store
