#include "pipeline/store/detections.h"

namespace windbob::store {

void replace_detections(const Database& db, const std::string& run_id,
                        const std::vector<Detection>& detections) {
  Statement del = db.prepare("DELETE FROM detection WHERE run_id = ?");
  del.bind_all(run_id);
  del.run();
  Statement ins = db.prepare(
      "INSERT INTO detection (run_id, frame, t_s, cx_px, cy_px, radius_px, score, status) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  for (const Detection& d : detections) {
    ins.bind_all(run_id, d.frame, d.t_s, d.cx_px, d.cy_px, d.radius_px, d.score, d.status);
    ins.run();
  }
}

std::vector<Detection> get_detections(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT frame, t_s, cx_px, cy_px, radius_px, score, status FROM detection "
      "WHERE run_id = ? ORDER BY frame");
  st.bind_all(run_id);
  std::vector<Detection> out;
  while (st.step()) {
    Detection d;
    d.frame = st.column_int(0);
    d.t_s = st.column_double(1);
    d.cx_px = st.column_optional_double(2);
    d.cy_px = st.column_optional_double(3);
    d.radius_px = st.column_optional_double(4);
    d.score = st.column_optional_double(5);
    d.status = st.column_text(6);
    out.push_back(std::move(d));
  }
  return out;
}

void put_tracking_settings(const Database& db, const std::string& run_id,
                           const TrackingSettings& s) {
  Statement st = db.prepare(
      "INSERT OR REPLACE INTO tracking_settings (run_id, colour_source, h_low, s_low, v_low, "
      "h_high, s_high, v_high, decoder, params_json) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  st.bind_all(run_id, s.colour_source, s.hsv_low[0], s.hsv_low[1], s.hsv_low[2], s.hsv_high[0],
              s.hsv_high[1], s.hsv_high[2], s.decoder, s.params_json);
  st.run();
}

std::optional<TrackingSettings> get_tracking_settings(const Database& db,
                                                      const std::string& run_id) {
  Statement st = db.prepare(
      "SELECT colour_source, h_low, s_low, v_low, h_high, s_high, v_high, decoder, params_json "
      "FROM tracking_settings WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  TrackingSettings s;
  s.colour_source = st.column_text(0);
  for (int i = 0; i < 3; ++i) {
    s.hsv_low[i] = st.column_double(1 + i);
    s.hsv_high[i] = st.column_double(4 + i);
  }
  s.decoder = st.column_text(7);
  s.params_json = st.column_text(8);
  return s;
}

}  // namespace windbob::store
