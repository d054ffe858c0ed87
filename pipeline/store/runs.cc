#include "pipeline/store/runs.h"

#include <stdexcept>

#include "pipeline/store/table_rows.h"

namespace windbob::store {

void put_campaign(const Database& db, const CampaignRecord& c) {
  db.run(
      "INSERT INTO campaign (campaign_id, name, manifest_path, manifest_json, updated_at) "
      "VALUES (1, ?, ?, ?, ?) ON CONFLICT (campaign_id) DO UPDATE SET name = excluded.name, "
      "manifest_path = excluded.manifest_path, manifest_json = excluded.manifest_json, "
      "updated_at = excluded.updated_at",
      c.name, c.manifest_path, c.manifest_json, utc_now_iso8601());
}

std::optional<CampaignRecord> get_campaign(const Database& db) {
  Statement st = db.prepare("SELECT name, manifest_path, manifest_json, updated_at FROM campaign");
  return st.next_row<CampaignRecord>([&](CampaignRecord& c) {
    st.read_all(c.name, c.manifest_path, c.manifest_json, c.updated_at);
  });
}

void put_run(const Database& db, const RunRecord& r) {
  // A different video invalidates what decode learnt about the old one.
  db.run(
      "UPDATE run SET fps = NULL, width = NULL, height = NULL, n_frames = NULL, "
      "duration_s = NULL, codec = NULL, checksum = NULL WHERE run_id = ? AND video_path <> ?",
      r.run_id, r.video_path);
  db.run(
      "INSERT INTO run (run_id, kind, throttle_pct, video_path, anemometer_log, anemometer_m_s, "
      "video_start_clock) VALUES (?, ?, ?, ?, ?, ?, ?) ON CONFLICT (run_id) DO UPDATE SET "
      "kind = excluded.kind, throttle_pct = excluded.throttle_pct, video_path = "
      "excluded.video_path, anemometer_log = excluded.anemometer_log, anemometer_m_s = "
      "excluded.anemometer_m_s, video_start_clock = excluded.video_start_clock",
      r.run_id, r.kind, r.throttle_pct, r.video_path, r.anemometer_log, r.anemometer_m_s,
      r.video_start_clock);
}

namespace {
// Prepares the select of the columns read_run reads: "… FROM run " + rest ("WHERE …",
// "ORDER BY …").
Statement select_runs(const Database& db, const std::string& rest) {
  return db.prepare(
      "SELECT run_id, kind, throttle_pct, video_path, anemometer_log, anemometer_m_s, "
      "video_start_clock, fps, width, height, n_frames, duration_s, codec, checksum FROM run " +
      rest);
}

void read_run(const Statement& st, RunRecord& r) {
  std::optional<double> fps;  // NULL until decoded, like the other video columns
  VideoInfo v;
  st.read_all(r.run_id, r.kind, r.throttle_pct, r.video_path, r.anemometer_log, r.anemometer_m_s,
              r.video_start_clock, fps, v.width, v.height, v.n_frames, v.duration_s, v.codec,
              v.checksum);
  if (!fps) return;
  v.fps = *fps;
  r.video = v;
}

std::vector<RunRecord> list_selected_runs(const Database& db, const std::string& rest) {
  Statement st = select_runs(db, rest);
  return st.all_rows<RunRecord>([&](RunRecord& r) { read_run(st, r); });
}
}  // namespace

std::optional<RunRecord> get_run(const Database& db, const std::string& run_id) {
  Statement st = select_runs(db, "WHERE run_id = ?");
  st.bind_all(run_id);
  return st.next_row<RunRecord>([&](RunRecord& r) { read_run(st, r); });
}

std::vector<RunRecord> list_runs(const Database& db) {
  return list_selected_runs(db, "ORDER BY kind = 'wind', throttle_pct, run_id");
}

std::vector<RunRecord> list_wind_runs(const Database& db) {
  return list_selected_runs(db, "WHERE kind = 'wind' ORDER BY throttle_pct, run_id");
}

std::vector<RunRecord> list_wind_runs(const Database& db, const std::vector<std::string>& run_ids) {
  if (run_ids.empty()) return list_wind_runs(db);
  std::vector<RunRecord> runs;
  for (const std::string& id : run_ids) {
    auto r = get_run(db, id);
    if (!r) throw std::runtime_error(db.path() + ": no run '" + id + "' in the store");
    runs.push_back(std::move(*r));
  }
  return runs;
}

void set_video_info(const Database& db, const std::string& run_id, const VideoInfo& v) {
  db.run(
      "UPDATE run SET fps = ?, width = ?, height = ?, n_frames = ?, duration_s = ?, codec = ?, "
      "checksum = ? WHERE run_id = ?",
      v.fps, v.width, v.height, v.n_frames, v.duration_s, v.codec, v.checksum, run_id);
}

void replace_frames(const Database& db, const std::string& run_id,
                    const std::vector<FrameTime>& frames) {
  delete_run_rows(db, "frame", run_id);
  Statement ins = prepare_insert(db, "frame", "run_id, frame, pts, t_s");
  for (const FrameTime& f : frames) ins.bind_all(run_id, f.frame, f.pts, f.t_s).run();
}

std::vector<FrameTime> get_frames(const Database& db, const std::string& run_id) {
  Statement st = select_run_rows(db, "frame", "frame, pts, t_s", run_id, "ORDER BY frame");
  return st.all_rows<FrameTime>([&](FrameTime& f) { st.read_all(f.frame, f.pts, f.t_s); });
}

}  // namespace windbob::store
