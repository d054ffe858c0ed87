#include "pipeline/store/camera.h"

#include <nlohmann/json.hpp>

namespace windbob::store {

std::int64_t insert_camera_calibration(const Database& db, const CameraRecord& c,
                                       const std::vector<CameraViewRecord>& views) {
  Statement ins = db.prepare(
      "INSERT INTO camera (created_at, source, calibration_file, model, image_width_px, "
      "image_height_px, fx_px, fy_px, cx_px, cy_px, distortion, rms_px, board, n_frames, n_views) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  ins.bind_all(c.created_at, c.source, c.calibration_file, c.model, c.image_width_px,
               c.image_height_px, c.fx_px, c.fy_px, c.cx_px, c.cy_px,
               nlohmann::json(c.distortion).dump(), c.rms_px, c.board_json, c.n_frames, c.n_views);
  ins.run();
  const std::int64_t id = db.last_insert_rowid();
  Statement view = db.prepare(
      "INSERT INTO camera_view (calibration_id, view, frame, rms_px, corners) VALUES (?, ?, ?, ?, "
      "?)");
  for (const CameraViewRecord& v : views) {
    view.bind_all(id, v.view, v.frame, v.rms_px, nlohmann::json(v.corners_px).dump());
    view.run();
  }
  return id;
}

std::optional<CameraRecord> latest_camera_calibration(const Database& db) {
  Statement st = db.prepare(
      "SELECT calibration_id, created_at, source, calibration_file, model, image_width_px, "
      "image_height_px, fx_px, fy_px, cx_px, cy_px, distortion, rms_px, board, n_frames, n_views "
      "FROM camera ORDER BY calibration_id DESC LIMIT 1");
  if (!st.step()) return std::nullopt;
  CameraRecord c;
  c.calibration_id = st.column_int(0);
  c.created_at = st.column_text(1);
  c.source = st.column_text(2);
  c.calibration_file = st.column_optional_text(3);
  c.model = st.column_text(4);
  c.image_width_px = static_cast<int>(st.column_int(5));
  c.image_height_px = static_cast<int>(st.column_int(6));
  c.fx_px = st.column_double(7);
  c.fy_px = st.column_double(8);
  c.cx_px = st.column_double(9);
  c.cy_px = st.column_double(10);
  c.distortion = nlohmann::json::parse(st.column_text(11)).get<std::vector<double>>();
  c.rms_px = st.column_double(12);
  c.board_json = st.column_text(13);
  c.n_frames = st.column_int(14);
  c.n_views = st.column_int(15);
  return c;
}

std::vector<CameraViewRecord> list_camera_views(const Database& db, std::int64_t calibration_id) {
  Statement st = db.prepare(
      "SELECT view, frame, rms_px, corners FROM camera_view WHERE calibration_id = ? ORDER BY "
      "view");
  st.bind_all(calibration_id);
  std::vector<CameraViewRecord> out;
  while (st.step()) {
    CameraViewRecord v;
    v.view = static_cast<int>(st.column_int(0));
    v.frame = st.column_text(1);
    v.rms_px = st.column_double(2);
    v.corners_px =
        nlohmann::json::parse(st.column_text(3)).get<std::vector<std::array<double, 2>>>();
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace windbob::store
