#pragma once
// Typed access to the campaign, its runs and their frame timelines (schema 001).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::store {

struct CampaignRecord {
  std::string name;
  std::string manifest_path;
  std::string manifest_json;
  std::string updated_at;  // set by put_campaign
};

// Inserts or replaces the store's one campaign row.
void put_campaign(const Database& db, const CampaignRecord& campaign);
std::optional<CampaignRecord> get_campaign(const Database& db);

// What windbob-decode learns from the container.
struct VideoInfo {
  double fps = 0;
  int width = 0, height = 0;
  std::int64_t n_frames = 0;
  double duration_s = 0;
  std::string codec;
  std::string checksum;
};

struct RunRecord {
  std::string run_id;
  std::string kind;  // free_swing | wind
  std::optional<double> throttle_pct;
  std::string video_path;
  std::optional<std::string> anemometer_log;
  std::optional<double> anemometer_m_s;
  std::optional<std::string> video_start_clock;
  std::optional<VideoInfo> video;  // absent until decoded
};

// Inserts a run or updates its manifest fields; decode's fields are kept unless
// the video path changed (then they are cleared: the old timeline is stale).
void put_run(const Database& db, const RunRecord& run);
std::optional<RunRecord> get_run(const Database& db, const std::string& run_id);
std::vector<RunRecord> list_runs(const Database& db);       // by kind, throttle, id
std::vector<RunRecord> list_wind_runs(const Database& db);  // by throttle, id
// The runs named (in that order; std::runtime_error naming the store and a run
// it lacks), or every wind run when `run_ids` is empty.
std::vector<RunRecord> list_wind_runs(const Database& db, const std::vector<std::string>& run_ids);
void set_video_info(const Database& db, const std::string& run_id, const VideoInfo& info);

struct FrameTime {
  std::int64_t frame = 0;
  std::optional<std::int64_t> pts;
  double t_s = 0;
};

// Replaces a run's whole timeline (call inside the decode transaction).
void replace_frames(const Database& db, const std::string& run_id,
                    const std::vector<FrameTime>& frames);
std::vector<FrameTime> get_frames(const Database& db, const std::string& run_id);

}  // namespace windbob::store
