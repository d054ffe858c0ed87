#include "pipeline/store/detections.h"

#include "pipeline/store/table_rows.h"

namespace windbob::store {

void replace_detections(const Database& db, const std::string& run_id,
                        const std::vector<Detection>& detections) {
  delete_run_rows(db, "detection", run_id);
  Statement ins =
      prepare_insert(db, "detection",
                     "run_id, frame, t_s, cx_px, cy_px, radius_px, score, status, sigma_px");
  for (const Detection& d : detections)
    ins.bind_all(run_id, d.frame, d.t_s, d.cx_px, d.cy_px, d.radius_px, d.score, d.status,
                 d.sigma_px)
        .run();
}

std::vector<Detection> get_detections(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "detection",
                                 "frame, t_s, cx_px, cy_px, radius_px, score, status, sigma_px",
                                 run_id, "ORDER BY frame");
  return st.all_rows<Detection>([&](Detection& d) {
    st.read_all(d.frame, d.t_s, d.cx_px, d.cy_px, d.radius_px, d.score, d.status, d.sigma_px);
  });
}

namespace {
// The columns after run_id, in the order put and get bind and read them.
constexpr const char* kTrackingColumns =
    "colour_source, h_low, s_low, v_low, h_high, s_high, v_high, decoder, params_json";
}  // namespace

void put_tracking_settings(const Database& db, const std::string& run_id,
                           const TrackingSettings& s) {
  insert_or_replace_row(db, "tracking_settings", std::string("run_id, ") + kTrackingColumns, run_id,
                        s.colour_source, s.hsv_low[0], s.hsv_low[1], s.hsv_low[2], s.hsv_high[0],
                        s.hsv_high[1], s.hsv_high[2], s.decoder, s.params_json);
}

std::optional<TrackingSettings> get_tracking_settings(const Database& db,
                                                      const std::string& run_id) {
  Statement st = select_run_rows(db, "tracking_settings", kTrackingColumns, run_id);
  return st.next_row<TrackingSettings>([&](TrackingSettings& s) {
    st.read_all(s.colour_source, s.hsv_low[0], s.hsv_low[1], s.hsv_low[2], s.hsv_high[0],
                s.hsv_high[1], s.hsv_high[2], s.decoder, s.params_json);
  });
}

}  // namespace windbob::store
