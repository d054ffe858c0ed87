#pragma once
// What the per-run frame stages (run_decode, run_track) report to their caller
// (the stage executable or `windbob run`): the common StageResult, with the
// stage, the run and the wall time.

#include <cstdint>
#include <string>

#include "pipeline/core/stage_contract.h"
#include "pipeline/store/stage_record.h"

namespace windbob::video {

using windbob::ProgressFn;

struct StageSummary : StageResult {
  std::string stage, run_id;
  double seconds = 0;  // wall time of the work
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
