#include "pipeline/video/decode_stage.h"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/params_hash.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_record.h"

namespace windbob::video {

namespace fs = std::filesystem;

namespace {

// What identifies the input file without reading it: a changed video makes the
// stage stale.
nlohmann::json file_identity(const std::string& path) {
  std::error_code ec;
  nlohmann::json id = {{"path", path}};
  if (fs::is_regular_file(path, ec)) id["size"] = fs::file_size(path, ec);
  const auto t = fs::last_write_time(path, ec);
  if (!ec) id["mtime"] = t.time_since_epoch().count();
  return id;
}

}  // namespace

StageSummary run_decode(const store::Database& db, const std::string& run_id,
                        const DecodeOptions& opt) {
  const auto run = store::get_run(db, run_id);
  if (!run) throw InputError(db.path(), "run " + run_id, "no such run in the store");
  const nlohmann::json params = {{"video", file_identity(run->video_path)},
                                 {"image_sequence_fps", opt.timeline.image_sequence_fps}};
  const store::StageKey key{kDecodeStage, run_id, params_hash(params)};
  // A run never decoded has nothing stored to stand for it.
  return run_frame_stage(
      db, key, !opt.force && run->video, run->video ? run->video->n_frames : 0,
      [&](const store::StageRecord& record, StageSummary& sum) {
        const auto t0 = std::chrono::steady_clock::now();
        const Timeline tl = read_timeline(run->video_path, opt.timeline);
        sum.frames = tl.info.n_frames;
        sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        sum.frames_per_s = sum.seconds > 0 ? sum.frames / sum.seconds : 0;
        sum.message = fmt::format("{} frames {}x{} {} at {:.3f} fps, {:.2f} s", tl.info.n_frames,
                                  tl.info.width, tl.info.height, tl.info.codec, tl.info.fps,
                                  tl.info.duration_s);
        if (tl.n_hidden)
          sum.message +=
              fmt::format("; edit list hides {} of {} frames", tl.n_hidden, tl.n_packets);
        if (tl.rotation_cw_deg)
          sum.message += fmt::format("; turned {} deg clockwise", tl.rotation_cw_deg);
        if (tl.frame_rate_varies())
          sum.message += fmt::format("; variable rate {:.2f}-{:.2f} fps", tl.fps_min, tl.fps_max);
        record.commit([&] {
          store::set_video_info(db, run_id, tl.info);
          store::replace_frames(db, run_id, tl.frames);
          return store::StageDone{sum.message, sum.frames_per_s};
        });
        if (opt.progress) opt.progress(sum.frames, sum.frames);
      });
}

}  // namespace windbob::video
