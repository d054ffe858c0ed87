#include "pipeline/store/kinematics.h"

#include "pipeline/store/table_rows.h"

namespace windbob::store {

namespace {
// The columns after run_id, in the order the calls bind and read them.
constexpr const char* kReferenceColumns =
    "rest_x_px, rest_y_px, rest_radius_px, pivot_x_px, pivot_y_px, pivot_source, "
    "pivot_fit_rms_px, length_px, downwind_sign, pixels_per_m, pivot_sigma_x_px, "
    "pivot_sigma_y_px, pivot_cov_xy_px2, camera_shift_x_px, camera_shift_y_px, theta_scale_sigma";
constexpr const char* kKinematicsColumns =
    "frame, t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2, phi_rad, x_m, y_m, z_m, "
    "sigma_theta_rad";
}  // namespace

std::vector<TrackedBall> tracked_balls(const Database& db, const std::string& run_id) {
  Statement st =
      select_run_rows(db, "detection", "frame, t_s, status, cx_px, cy_px, radius_px, sigma_px",
                      run_id, "ORDER BY frame");
  return st.all_rows<TrackedBall>([&](TrackedBall& b) {
    st.read_all(b.frame, b.t_s, b.status, b.cx_px, b.cy_px, b.radius_px, b.sigma_px);
  });
}

void put_reference(const Database& db, const std::string& run_id, const ReferenceRecord& r) {
  insert_or_replace_row(db, "reference", std::string("run_id, ") + kReferenceColumns, run_id,
                        r.rest_x_px, r.rest_y_px, r.rest_radius_px, r.pivot_x_px, r.pivot_y_px,
                        r.pivot_source, r.pivot_fit_rms_px, r.length_px, r.downwind_sign,
                        r.pixels_per_m, r.pivot_sigma_x_px, r.pivot_sigma_y_px, r.pivot_cov_xy_px2,
                        r.camera_shift_x_px, r.camera_shift_y_px, r.theta_scale_sigma);
}

std::optional<ReferenceRecord> get_reference(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "reference", kReferenceColumns, run_id);
  return st.next_row<ReferenceRecord>([&](ReferenceRecord& r) {
    st.read_all(r.rest_x_px, r.rest_y_px, r.rest_radius_px, r.pivot_x_px, r.pivot_y_px,
                r.pivot_source, r.pivot_fit_rms_px, r.length_px, r.downwind_sign, r.pixels_per_m,
                r.pivot_sigma_x_px, r.pivot_sigma_y_px, r.pivot_cov_xy_px2, r.camera_shift_x_px,
                r.camera_shift_y_px, r.theta_scale_sigma);
  });
}

void replace_kinematics(const Database& db, const std::string& run_id,
                        const std::vector<KinematicsRow>& rows) {
  delete_run_rows(db, "kinematics", run_id);
  Statement ins = prepare_insert(db, "kinematics", std::string("run_id, ") + kKinematicsColumns);
  for (const auto& r : rows)
    ins.bind_all(run_id, r.frame, r.t_s, r.theta_rad, r.theta_dot_rad_s, r.theta_ddot_rad_s2,
                 r.phi_rad, r.x_m, r.y_m, r.z_m, r.sigma_theta_rad)
        .run();
}

std::vector<KinematicsRow> get_kinematics(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "kinematics", kKinematicsColumns, run_id, "ORDER BY frame");
  return st.all_rows<KinematicsRow>([&](KinematicsRow& r) {
    st.read_all(r.frame, r.t_s, r.theta_rad, r.theta_dot_rad_s, r.theta_ddot_rad_s2, r.phi_rad,
                r.x_m, r.y_m, r.z_m, r.sigma_theta_rad);
  });
}

void put_kinematics_filter(const Database& db, const std::string& run_id,
                           const KinematicsFilterRecord& f) {
  insert_or_replace_row(db, "kinematics_filter", "run_id, method, cutoff_hz, order_n, params_json",
                        run_id, f.method, f.cutoff_hz, f.order_n, f.params_json);
}

std::optional<KinematicsFilterRecord> get_kinematics_filter(const Database& db,
                                                            const std::string& run_id) {
  Statement st =
      select_run_rows(db, "kinematics_filter", "method, cutoff_hz, order_n, params_json", run_id);
  return st.next_row<KinematicsFilterRecord>([&](KinematicsFilterRecord& f) {
    st.read_all(f.method, f.cutoff_hz, f.order_n, f.params_json);
  });
}

}  // namespace windbob::store
