#include "pipeline/store/camera_pose.h"

namespace windbob::store {

void put_camera_pose(const Database& db, const std::string& run_id,
                     const std::optional<CameraPoseRecord>& pose) {
  Statement del = db.prepare("DELETE FROM camera_pose WHERE run_id = ?");
  del.bind_all(run_id);
  del.run();
  if (!pose) return;
  const CameraPoseRecord& p = *pose;
  Statement st = db.prepare(
      "INSERT INTO camera_pose (run_id, source, pan_deg, pan_sigma_deg, tilt_deg, tilt_sigma_deg, "
      "pivot_depth_m, pivot_depth_sigma_m, rms_px, n_points, camera_x_m, camera_y_m, camera_z_m) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  st.bind_all(run_id, p.source, p.pan_deg, p.pan_sigma_deg, p.tilt_deg, p.tilt_sigma_deg,
              p.pivot_depth_m, p.pivot_depth_sigma_m, p.rms_px, p.n_points, p.camera_x_m,
              p.camera_y_m, p.camera_z_m);
  st.run();
}

std::optional<CameraPoseRecord> get_camera_pose(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT pan_deg, pan_sigma_deg, tilt_deg, tilt_sigma_deg, pivot_depth_m, "
      "pivot_depth_sigma_m, rms_px, n_points, source, camera_x_m, camera_y_m, camera_z_m "
      "FROM camera_pose WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  CameraPoseRecord p;
  p.pan_deg = st.column_double(0);
  p.pan_sigma_deg = st.column_optional_double(1);
  p.tilt_deg = st.column_double(2);
  p.tilt_sigma_deg = st.column_optional_double(3);
  p.pivot_depth_m = st.column_double(4);
  p.pivot_depth_sigma_m = st.column_optional_double(5);
  p.rms_px = st.column_optional_double(6);
  p.n_points = st.column_int(7);
  p.source = st.column_text(8);
  p.camera_x_m = st.column_double(9);
  p.camera_y_m = st.column_double(10);
  p.camera_z_m = st.column_double(11);
  return p;
}

}  // namespace windbob::store
