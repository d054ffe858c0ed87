#pragma once
// Typed access to the camera's fitted pose (schema 012): pan and tilt of
// the pivot frame relative to a camera looking square at the swing plane, and
// the pivot's depth, each with its 1σ, and the camera centre in the pivot
// frame; one row per run filmed with intrinsics (the kinematics stage writes it
// with the run's reference).

#include <cstdint>
#include <optional>
#include <string>

#include "pipeline/store/database.h"

namespace windbob::store {

struct CameraPoseRecord {
  std::string source = "free_swing";  // free_swing | square
  double pan_deg = 0, tilt_deg = 0, pivot_depth_m = 0;
  std::optional<double> pan_sigma_deg, tilt_sigma_deg, pivot_depth_sigma_m;
  std::optional<double> rms_px;
  std::int64_t n_points = 0;
  double camera_x_m = 0, camera_y_m = 0, camera_z_m = 0;  // camera centre, pivot frame
};

// Replaces the run's pose; nullopt deletes it.
void put_camera_pose(const Database& db, const std::string& run_id,
                     const std::optional<CameraPoseRecord>& pose);
std::optional<CameraPoseRecord> get_camera_pose(const Database& db, const std::string& run_id);

}  // namespace windbob::store
