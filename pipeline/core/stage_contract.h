#pragma once
// What every stage of the pipeline takes and gives back, so that its executable
// and `windbob run` call it the same way. A per-run stage is
//   Outcome run_<stage>(const store::Database&, const std::string& run_id, const Options&)
// and a campaign-wide stage
//   Outcome run_<stage>(const store::Database&, const Options&)
// with Options derived from StageOptions and Outcome from StageResult; the
// bookkeeping around the work (freshness, transaction, 'ok' or 'failed') is
// store::record_stage_run's (pipeline/store/stage_record.h).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace windbob {

// Called now and then with frames done and the total (0 when not yet known).
// May throw to stop the work (the driver does on a second Ctrl-C).
using ProgressFn = std::function<void(std::int64_t frames_done, std::int64_t frames_total)>;

struct StageOptions {
  bool force = false;   // redo the work even when the stored result is fresh
  ProgressFn progress;  // optional
};

struct StageResult {
  bool skipped = false;               // fresh: same inputs, settings and code version
  std::int64_t frames = 0;            // frames processed (or in the stored result when skipped)
  double frames_per_s = 0;            // 0 for stages that do not work frame by frame
  std::string message;                // one line for the log
  std::vector<std::string> warnings;  // each names its run and what is wrong
};

}  // namespace windbob
