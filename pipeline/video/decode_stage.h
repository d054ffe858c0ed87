#pragma once
// windbob-decode for one run: reads the run's video timeline (timeline.h) and
// stores fps, size, frame count, codec, checksum and the per-frame timestamps in
// one transaction together with its stage_run 'ok'. A failure (missing, empty,
// truncated or unreadable video) is recorded as a failed stage_run, rethrown as
// windbob::InputError, and leaves the run's previous timeline untouched.
//
// The driver calls run_decode(db, run_id, options) per run; skipped (fresh) when
// the video file (path, size, modification time), the options and the code
// version are unchanged, unless options.force.

#include <string>

#include "pipeline/store/database.h"
#include "pipeline/video/stage_summary.h"
#include "pipeline/video/timeline.h"

namespace windbob::video {

struct DecodeOptions : StageOptions {
  TimelineOptions timeline;
};

constexpr const char* kDecodeStage = "decode";

StageSummary run_decode(const store::Database& db, const std::string& run_id,
                        const DecodeOptions& options = {});

}  // namespace windbob::video
