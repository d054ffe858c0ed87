#include "pipeline/store/runs.h"

namespace windbob::store {

void put_campaign(const Database& db, const CampaignRecord& c) {
  Statement st = db.prepare(
      "INSERT INTO campaign (campaign_id, name, manifest_path, manifest_json, updated_at) "
      "VALUES (1, ?, ?, ?, ?) ON CONFLICT (campaign_id) DO UPDATE SET name = excluded.name, "
      "manifest_path = excluded.manifest_path, manifest_json = excluded.manifest_json, "
      "updated_at = excluded.updated_at");
  st.bind_all(c.name, c.manifest_path, c.manifest_json, utc_now_iso8601());
  st.run();
}

std::optional<CampaignRecord> get_campaign(const Database& db) {
  Statement st = db.prepare("SELECT name, manifest_path, manifest_json, updated_at FROM campaign");
  if (!st.step()) return std::nullopt;
  return CampaignRecord{st.column_text(0), st.column_text(1), st.column_text(2), st.column_text(3)};
}

void put_run(const Database& db, const RunRecord& r) {
  {
    // A different video invalidates what decode learnt about the old one.
    Statement st = db.prepare(
        "UPDATE run SET fps = NULL, width = NULL, height = NULL, n_frames = NULL, "
        "duration_s = NULL, codec = NULL, checksum = NULL WHERE run_id = ? AND video_path <> ?");
    st.bind_all(r.run_id, r.video_path);
    st.run();
  }
  Statement st = db.prepare(
      "INSERT INTO run (run_id, kind, throttle_pct, video_path, anemometer_log, anemometer_m_s, "
      "video_start_clock) VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (run_id) DO UPDATE SET "
      "kind = excluded.kind, throttle_pct = excluded.throttle_pct, video_path = "
      "excluded.video_path, anemometer_log = excluded.anemometer_log, anemometer_m_s = "
      "excluded.anemometer_m_s, video_start_clock = excluded.video_start_clock");
  st.bind_all(r.run_id, r.kind, r.throttle_pct, r.video_path, r.anemometer_log, r.anemometer_m_s,
              r.video_start_clock);
  st.run();
}

namespace {
constexpr const char* kRunColumns =
    "run_id, kind, throttle_pct, video_path, anemometer_log, anemometer_m_s, video_start_clock, "
    "fps, width, height, n_frames, duration_s, codec, checksum";

RunRecord read_run(const Statement& st) {
  RunRecord r;
  r.run_id = st.column_text(0);
  r.kind = st.column_text(1);
  r.throttle_pct = st.column_optional_double(2);
  r.video_path = st.column_text(3);
  r.anemometer_log = st.column_optional_text(4);
  r.anemometer_m_s = st.column_optional_double(5);
  r.video_start_clock = st.column_optional_text(6);
  if (!st.is_null(7)) {
    VideoInfo v;
    v.fps = st.column_double(7);
    v.width = static_cast<int>(st.column_int(8));
    v.height = static_cast<int>(st.column_int(9));
    v.n_frames = st.column_int(10);
    v.duration_s = st.column_double(11);
    v.codec = st.column_text(12);
    v.checksum = st.column_text(13);
    r.video = v;
  }
  return r;
}
}  // namespace

std::optional<RunRecord> get_run(const Database& db, const std::string& run_id) {
  Statement st = db.prepare(std::string("SELECT ") + kRunColumns + " FROM run WHERE run_id = ?");
  st.bind_all(run_id);
  if (!st.step()) return std::nullopt;
  return read_run(st);
}

std::vector<RunRecord> list_runs(const Database& db) {
  Statement st = db.prepare(std::string("SELECT ") + kRunColumns +
                            " FROM run ORDER BY kind = 'wind', throttle_pct, run_id");
  std::vector<RunRecord> out;
  while (st.step()) out.push_back(read_run(st));
  return out;
}

std::vector<RunRecord> list_wind_runs(const Database& db) {
  Statement st = db.prepare(std::string("SELECT ") + kRunColumns +
                            " FROM run WHERE kind = 'wind' ORDER BY throttle_pct, run_id");
  std::vector<RunRecord> out;
  while (st.step()) out.push_back(read_run(st));
  return out;
}

void set_video_info(const Database& db, const std::string& run_id, const VideoInfo& v) {
  Statement st = db.prepare(
      "UPDATE run SET fps = ?, width = ?, height = ?, n_frames = ?, duration_s = ?, codec = ?, "
      "checksum = ? WHERE run_id = ?");
  st.bind_all(v.fps, v.width, v.height, v.n_frames, v.duration_s, v.codec, v.checksum, run_id);
  st.run();
}

void replace_frames(const Database& db, const std::string& run_id,
                    const std::vector<FrameTime>& frames) {
  Statement del = db.prepare("DELETE FROM frame WHERE run_id = ?");
  del.bind_all(run_id);
  del.run();
  Statement ins = db.prepare("INSERT INTO frame (run_id, frame, pts, t_s) VALUES (?, ?, ?, ?)");
  for (const FrameTime& f : frames) {
    ins.bind_all(run_id, f.frame, f.pts, f.t_s);
    ins.run();
  }
}

std::vector<FrameTime> get_frames(const Database& db, const std::string& run_id) {
  Statement st = db.prepare("SELECT frame, pts, t_s FROM frame WHERE run_id = ? ORDER BY frame");
  st.bind_all(run_id);
  std::vector<FrameTime> out;
  while (st.step()) {
    FrameTime f;
    f.frame = st.column_int(0);
    if (!st.is_null(1)) f.pts = st.column_int(1);
    f.t_s = st.column_double(2);
    out.push_back(f);
  }
  return out;
}

}  // namespace windbob::store
