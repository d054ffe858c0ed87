#pragma once
// What `windbob run` shows while it works: on a terminal, one live line per
// running run (stage, frames, fps, ETA) redrawn in place under the log; otherwise
// plain spdlog lines (a progress line per run every few seconds). Thread-safe.

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

#include <spdlog/spdlog.h>

namespace windbob::campaign {

class DriverProgress {
 public:
  DriverProgress(bool terminal, double log_every_s = 5.0);
  ~DriverProgress();

  void begin(const std::string& run, const std::string& stage);
  void update(const std::string& run, std::int64_t done, std::int64_t total);
  void end(const std::string& run);
  void log(spdlog::level::level_enum level, const std::string& message);

  // "1234/1800 frames  512 fps  ETA 1.1 s" (fps and ETA once measurable).
  static std::string describe(std::int64_t done, std::int64_t total, double seconds);

 private:
  using Clock = std::chrono::steady_clock;
  struct Line {
    std::string stage;
    std::int64_t done = 0, total = 0;
    Clock::time_point started, last_shown;
  };
  void erase_locked();
  void draw_locked();

  const bool terminal_;
  const double log_every_s_;
  std::mutex mutex_;
  std::map<std::string, Line> lines_;
  int drawn_ = 0;
  Clock::time_point last_draw_;
};

}  // namespace windbob::campaign
