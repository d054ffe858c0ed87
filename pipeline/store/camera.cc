#include "pipeline/store/camera.h"

#include <nlohmann/json.hpp>

#include "pipeline/store/table_rows.h"

namespace windbob::store {

std::int64_t insert_camera_calibration(const Database& db, const CameraRecord& c,
                                       const std::vector<CameraViewRecord>& views) {
  insert_row(db, "camera",
             "created_at, source, calibration_file, model, image_width_px, image_height_px, fx_px, "
             "fy_px, cx_px, cy_px, distortion, rms_px, board, n_frames, n_views",
             c.created_at, c.source, c.calibration_file, c.model, c.image_width_px,
             c.image_height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px,
             nlohmann::json(c.distortion).dump(), c.rms_px, c.board_json, c.n_frames, c.n_views);
  const std::int64_t id = db.last_insert_rowid();
  Statement view =
      prepare_insert(db, "camera_view", "calibration_id, view, frame, rms_px, corners");
  for (const CameraViewRecord& v : views)
    view.bind_all(id, v.view, v.frame, v.rms_px, nlohmann::json(v.corners_px).dump()).run();
  return id;
}

std::optional<CameraRecord> latest_camera_calibration(const Database& db) {
  Statement st = db.prepare(
      "SELECT calibration_id, created_at, source, calibration_file, model, image_width_px, "
      "image_height_px, fx_px, fy_px, cx_px, cy_px, distortion, rms_px, board, n_frames, n_views "
      "FROM camera ORDER BY calibration_id DESC LIMIT 1");
  return st.next_row<CameraRecord>([&](CameraRecord& c) {
    std::string distortion_json;
    st.read_all(c.calibration_id, c.created_at, c.source, c.calibration_file, c.model,
                c.image_width_px, c.image_height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px,
                distortion_json, c.rms_px, c.board_json, c.n_frames, c.n_views);
    c.distortion = nlohmann::json::parse(distortion_json).get<std::vector<double>>();
  });
}

std::vector<CameraViewRecord> list_camera_views(const Database& db, std::int64_t calibration_id) {
  Statement st = db.query(
      "SELECT view, frame, rms_px, corners FROM camera_view WHERE calibration_id = ? ORDER BY "
      "view",
      calibration_id);
  return st.all_rows<CameraViewRecord>([&](CameraViewRecord& v) {
    std::string corners_json;
    st.read_all(v.view, v.frame, v.rms_px, corners_json);
    v.corners_px = nlohmann::json::parse(corners_json).get<std::vector<std::array<double, 2>>>();
  });
}

}  // namespace windbob::store
