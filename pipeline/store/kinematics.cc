#include "pipeline/store/kinematics.h"

namespace windbob::store {

std::vector<TrackedBall> tracked_balls(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT frame, t_s, status, cx_px, cy_px, radius_px FROM detection WHERE run_id = ? "
      "ORDER BY frame");
  st.bind_all(run_id);
  std::vector<TrackedBall> out;
  while (st.step())
    out.push_back({st.column_int(0), st.column_double(1), st.column_text(2),
                   st.column_optional_double(3), st.column_optional_double(4),
                   st.column_optional_double(5)});
  return out;
}

void put_reference(const Database& db, const std::string& run_id, const ReferenceRecord& r) {
  Statement st = db.prepare(
      "INSERT OR REPLACE INTO reference (run_id, rest_x_px, rest_y_px, rest_radius_px, "
      "pivot_x_px, pivot_y_px, pivot_source, pivot_fit_rms_px, length_px, downwind_sign, "
      "pixels_per_m, pivot_sigma_x_px, pivot_sigma_y_px, pivot_cov_xy_px2, camera_shift_x_px, "
      "camera_shift_y_px, theta_scale_sigma) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?)");
  st.bind_all(run_id, r.rest_x_px, r.rest_y_px, r.rest_radius_px, r.pivot_x_px, r.pivot_y_px,
              r.pivot_source, r.pivot_fit_rms_px, r.length_px, r.downwind_sign, r.pixels_per_m,
              r.pivot_sigma_x_px, r.pivot_sigma_y_px, r.pivot_cov_xy_px2, r.camera_shift_x_px,
              r.camera_shift_y_px, r.theta_scale_sigma);
  st.run();
}

std::optional<ReferenceRecord> get_reference(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT rest_x_px, rest_y_px, rest_radius_px, pivot_x_px, pivot_y_px, pivot_source, "
      "pivot_fit_rms_px, length_px, downwind_sign, pixels_per_m, pivot_sigma_x_px, "
      "pivot_sigma_y_px, pivot_cov_xy_px2, camera_shift_x_px, camera_shift_y_px, "
      "theta_scale_sigma FROM reference WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  ReferenceRecord r;
  r.rest_x_px = st.column_double(0);
  r.rest_y_px = st.column_double(1);
  r.rest_radius_px = st.column_optional_double(2);
  r.pivot_x_px = st.column_double(3);
  r.pivot_y_px = st.column_double(4);
  r.pivot_source = st.column_text(5);
  r.pivot_fit_rms_px = st.column_optional_double(6);
  r.length_px = st.column_optional_double(7);
  r.downwind_sign = static_cast<int>(st.column_int(8));
  r.pixels_per_m = st.column_optional_double(9);
  r.pivot_sigma_x_px = st.column_optional_double(10);
  r.pivot_sigma_y_px = st.column_optional_double(11);
  r.pivot_cov_xy_px2 = st.column_optional_double(12);
  r.camera_shift_x_px = st.column_optional_double(13);
  r.camera_shift_y_px = st.column_optional_double(14);
  r.theta_scale_sigma = st.column_optional_double(15);
  return r;
}

void replace_kinematics(const Database& db, const std::string& run_id,
                        const std::vector<KinematicsRow>& rows) {
  Statement del = db.prepare("DELETE FROM kinematics WHERE run_id = ?");
  del.bind_all(run_id);
  del.run();
  Statement ins = db.prepare(
      "INSERT INTO kinematics (run_id, frame, t_s, theta_rad, theta_dot_rad_s, "
      "theta_ddot_rad_s2, phi_rad, x_m, y_m, z_m) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const auto& r : rows) {
    ins.bind_all(run_id, r.frame, r.t_s, r.theta_rad, r.theta_dot_rad_s, r.theta_ddot_rad_s2,
                 r.phi_rad, r.x_m, r.y_m, r.z_m);
    ins.run();
  }
}

std::vector<KinematicsRow> get_kinematics(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT frame, t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2, phi_rad, x_m, y_m, z_m "
      "FROM kinematics WHERE run_id = ? ORDER BY frame");
  st.bind_all(run_id);
  std::vector<KinematicsRow> out;
  while (st.step())
    out.push_back({st.column_int(0), st.column_double(1), st.column_optional_double(2),
                   st.column_optional_double(3), st.column_optional_double(4),
                   st.column_optional_double(5), st.column_optional_double(6),
                   st.column_optional_double(7), st.column_optional_double(8)});
  return out;
}

void put_kinematics_filter(const Database& db, const std::string& run_id,
                           const KinematicsFilterRecord& f) {
  Statement st = db.prepare(
      "INSERT OR REPLACE INTO kinematics_filter (run_id, method, cutoff_hz, order_n, params_json) "
      "VALUES (?, ?, ?, ?, ?)");
  st.bind_all(run_id, f.method, f.cutoff_hz, f.order_n, f.params_json);
  st.run();
}

std::optional<KinematicsFilterRecord> get_kinematics_filter(const Database& db,
                                                            const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT method, cutoff_hz, order_n, params_json FROM kinematics_filter WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  KinematicsFilterRecord f;
  f.method = st.column_text(0);
  f.cutoff_hz = st.column_optional_double(1);
  if (!st.is_null(2)) f.order_n = static_cast<int>(st.column_int(2));
  f.params_json = st.column_text(3);
  return f;
}

}  // namespace windbob::store
