#include "pipeline/store/camera_pose.h"

#include "pipeline/store/table_rows.h"

namespace windbob::store {

namespace {
// The columns after run_id, in the order put and get bind and read them.
constexpr const char* kPoseColumns =
    "source, pan_deg, pan_sigma_deg, tilt_deg, tilt_sigma_deg, pivot_depth_m, "
    "pivot_depth_sigma_m, rms_px, n_points, camera_x_m, camera_y_m, camera_z_m";
}  // namespace

void put_camera_pose(const Database& db, const std::string& run_id,
                     const std::optional<CameraPoseRecord>& pose) {
  delete_run_rows(db, "camera_pose", run_id);
  if (!pose) return;
  const CameraPoseRecord& p = *pose;
  insert_row(db, "camera_pose", std::string("run_id, ") + kPoseColumns, run_id, p.source, p.pan_deg,
             p.pan_sigma_deg, p.tilt_deg, p.tilt_sigma_deg, p.pivot_depth_m, p.pivot_depth_sigma_m,
             p.rms_px, p.n_points, p.camera_x_m, p.camera_y_m, p.camera_z_m);
}

std::optional<CameraPoseRecord> get_camera_pose(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "camera_pose", kPoseColumns, run_id);
  return st.next_row<CameraPoseRecord>([&](CameraPoseRecord& p) {
    st.read_all(p.source, p.pan_deg, p.pan_sigma_deg, p.tilt_deg, p.tilt_sigma_deg, p.pivot_depth_m,
                p.pivot_depth_sigma_m, p.rms_px, p.n_points, p.camera_x_m, p.camera_y_m,
                p.camera_z_m);
  });
}

}  // namespace windbob::store
