#pragma once
// `windbob run`: every stage of driver_stages() over every run of a campaign,
// runs in parallel up to `jobs`, fresh stages skipped, each stage's results
// committed in its own transaction — so the driver can be killed at any moment
// and rerun to the same store. A failing stage stops only its own run's later
// stages; the other runs go on, and the summary says what failed and why.

#include <atomic>
#include <set>
#include <string>
#include <vector>

#include "pipeline/campaign/driver_stages.h"

namespace windbob::campaign {

enum class ProgressStyle { kAuto, kTerminal, kLog };

struct DriverOptions {
  std::string store_path;  // empty: <manifest folder>/<campaign>.sqlite
  int jobs = 1;
  std::set<std::string> force;                    // stage names, or "all"
  std::string until;                              // last stage to run (empty: all), e.g. kinematics
  ProgressStyle progress = ProgressStyle::kAuto;  // auto: terminal when stderr is a tty
};

struct StageOutcome {
  std::string stage, run_id;  // run_id empty for campaign-wide stages
  enum class Status { kOk, kSkipped, kFailed, kNotRun } status = Status::kOk;
  std::string message;  // why it failed / was not run, or the stage's log line
};

struct DriverResult {
  std::string store_path;
  std::vector<StageOutcome> outcomes;  // in execution order
  bool interrupted = false;            // stopped by SIGINT / SIGTERM
  int failed() const;
  bool ok() const { return !interrupted && failed() == 0; }
};

// The default store of a manifest: next to it, named after the campaign.
std::string default_store_path(const std::string& manifest_path, const std::string& campaign);

// Throws windbob::InputError for a bad manifest or an unknown --force name;
// stage failures are reported in the result, not thrown.
DriverResult run_campaign(const std::string& manifest_path, const DriverOptions& options,
                          const std::vector<StageEntry>& stages = driver_stages());

// Ask a running run_campaign to stop: the first request lets running stages
// finish their transaction and starts nothing new; a second one interrupts the
// running stages at their next progress report (their transaction rolls back).
// Async-signal-safe.
void request_stop();
// SIGINT and SIGTERM call request_stop().
void install_stop_signal_handlers();
// Resets the stop requests (for tests running several campaigns).
void clear_stop_requests();

}  // namespace windbob::campaign
