#pragma once
// What a per-run stage function (run_decode, run_track, …) reports to its caller
// (the stage executable or `windbob run`), and how it reports progress.

#include <cstdint>
#include <functional>
#include <string>

#include "pipeline/store/stage_record.h"

namespace windbob::video {

// Called now and then with frames done and the total (0 when not yet known).
using ProgressFn = std::function<void(std::int64_t frames_done, std::int64_t frames_total)>;

struct StageSummary {
  std::string stage, run_id;
  bool skipped = false;     // fresh: same inputs, parameters and code version
  std::int64_t frames = 0;  // frames processed (or in the stored result when skipped)
  double seconds = 0;       // wall time of the work
  double frames_per_s = 0;
  std::string message;  // one line for logs
};

// A per-run frame stage (decode, track) under its bookkeeping: when `may_skip`
// and fresh, skipped with the stored result's `stored_frames`; else
// work(record, summary) does the run, fills the summary and commits its
// results with record.commit.
template <class Work>
StageSummary run_frame_stage(const store::Database& db, const store::StageKey& key, bool may_skip,
                             std::int64_t stored_frames, Work&& work) {
  StageSummary sum;
  sum.stage = key.stage;
  sum.run_id = key.run_id.value_or("");
  if (may_skip && store::is_fresh(db, key)) {
    sum.skipped = true;
    sum.frames = stored_frames;
    sum.message = "fresh, skipped";
    return sum;
  }
  return store::record_stage_run(db, key, [&](const store::StageRecord& record) {
    work(record, sum);
    return sum;
  });
}

}  // namespace windbob::video
