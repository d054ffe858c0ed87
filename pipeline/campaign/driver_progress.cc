#include "pipeline/campaign/driver_progress.h"

#include <cstdio>

#include <fmt/format.h>

namespace windbob::campaign {

DriverProgress::DriverProgress(bool terminal, double log_every_s)
    : terminal_(terminal), log_every_s_(log_every_s) {}

DriverProgress::~DriverProgress() {
  std::lock_guard lock(mutex_);
  erase_locked();
}

std::string DriverProgress::describe(std::int64_t done, std::int64_t total, double seconds) {
  std::string s = total > 0 ? fmt::format("{}/{} frames", (long long)done, (long long)total)
                            : fmt::format("{} frames", (long long)done);
  if (seconds > 0.2 && done > 0) {
    const double fps = done / seconds;
    s += fmt::format("  {:.0f} fps", fps);
    if (total > done) {
      s += fmt::format("  ETA {:.1f} s", (total - done) / fps);
    }
  }
  return s;
}

void DriverProgress::begin(const std::string& run, const std::string& stage) {
  std::lock_guard lock(mutex_);
  Line& l = lines_[run];
  l = Line{stage, 0, 0, Clock::now(), Clock::now()};
  if (terminal_) {
    erase_locked();
    draw_locked();
  }
}

void DriverProgress::update(const std::string& run, std::int64_t done, std::int64_t total) {
  std::lock_guard lock(mutex_);
  auto it = lines_.find(run);
  if (it == lines_.end()) return;
  Line& l = it->second;
  l.done = done, l.total = total;
  const auto now = Clock::now();
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) return;
    erase_locked();
    draw_locked();
  } else if (std::chrono::duration<double>(now - l.last_shown).count() >= log_every_s_) {
    l.last_shown = now;
    spdlog::info("{} {}: {}", run, l.stage,
                 describe(done, total, std::chrono::duration<double>(now - l.started).count()));
  }
}

void DriverProgress::end(const std::string& run) {
  std::lock_guard lock(mutex_);
  if (terminal_) erase_locked();
  lines_.erase(run);
  if (terminal_) draw_locked();
}

void DriverProgress::log(spdlog::level::level_enum level, const std::string& message) {
  std::lock_guard lock(mutex_);
  if (terminal_) erase_locked();
  spdlog::log(level, "{}", message);
  spdlog::default_logger()->flush();
  if (terminal_) draw_locked();
}

void DriverProgress::erase_locked() {
  for (; drawn_ > 0; --drawn_) std::fputs("\033[1A\033[2K", stderr);
  std::fflush(stderr);
}

void DriverProgress::draw_locked() {
  const auto now = Clock::now();
  for (const auto& [run, l] : lines_) {
    const double s = std::chrono::duration<double>(now - l.started).count();
    fmt::print(stderr, "  {:<12} {:<10} {}\n", run, l.stage, describe(l.done, l.total, s));
    ++drawn_;
  }
  std::fflush(stderr);
  last_draw_ = now;
}

}  // namespace windbob::campaign
