#pragma once
// What a per-run stage function (run_decode, run_track, …) reports to its caller
// (the stage executable or `windbob run`), and how it reports progress.

#include <cstdint>
#include <functional>
#include <string>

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

}  // namespace windbob::video
