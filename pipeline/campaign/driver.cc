#include "pipeline/campaign/driver.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pipeline/campaign/driver_progress.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/store_lock.h"

namespace windbob::campaign {

namespace {
namespace fs = std::filesystem;

std::atomic<int> g_stop_requests{0};
static_assert(std::atomic<int>::is_always_lock_free, "signal handler needs a lock-free counter");

extern "C" void on_stop_signal(int) { request_stop(); }

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

store::RunRecord run_record(const Run& r) {
  store::RunRecord rec;
  rec.run_id = r.id;
  rec.kind = run_kind_name(r.kind);
  rec.throttle_pct = r.throttle_pct;
  rec.video_path = fs::absolute(r.video).lexically_normal().string();
  if (!r.anemometer_log.empty())
    rec.anemometer_log = fs::absolute(r.anemometer_log).lexically_normal().string();
  rec.anemometer_m_s = r.anemometer_m_s;
  if (!r.video_start_clock.empty()) rec.video_start_clock = r.video_start_clock;
  return rec;
}

// Consecutive stages that run together: a campaign-wide stage alone, or the
// per-run stages between two barriers.
struct Phase {
  StageScope scope = StageScope::kPerRun;
  std::vector<const StageEntry*> stages;
};

std::vector<Phase> phases_of(const std::vector<StageEntry>& stages) {
  std::vector<Phase> phases;
  for (const auto& s : stages) {
    const bool joins = !phases.empty() && s.scope == StageScope::kPerRun &&
                       phases.back().scope == StageScope::kPerRun && !s.after_all_runs;
    if (!joins) phases.push_back({s.scope, {}});
    phases.back().stages.push_back(&s);
  }
  return phases;
}

class Campaign {
 public:
  Campaign(const std::string& store_path, const DriverOptions& options, DriverProgress& progress)
      : store_path_(store_path), options_(options), progress_(progress) {}

  // Runs one stage and records its outcome; true when it succeeded or was fresh.
  bool run_stage(const store::Database& db, const StageEntry& stage, const std::string& run_id) {
    StageOutcome out{stage.name, run_id, StageOutcome::Status::kOk, ""};
    const std::string label = run_id.empty() ? "(campaign)" : run_id;
    if (g_stop_requests.load() > 0) {
      out.status = StageOutcome::Status::kNotRun;
      out.message = "not started: interrupted";
      record(out);
      return false;
    }
    progress_.begin(label, stage.name);
    StageContext ctx{db, run_id,
                     options_.force.count("all") > 0 || options_.force.count(stage.name) > 0,
                     [&](std::int64_t done, std::int64_t total) {
                       if (g_stop_requests.load() > 1) throw Interrupted();
                       progress_.update(label, done, total);
                     }};
    try {
      const StageResult r = stage.run(ctx);
      out.status = r.skipped ? StageOutcome::Status::kSkipped : StageOutcome::Status::kOk;
      out.message = r.message;
      // The log names each warning (a short or sparse window, a run left out).
      for (const std::string& w : r.warnings) out.message += "; warning: " + w;
    } catch (const std::exception& e) {
      out.status = StageOutcome::Status::kFailed;
      out.message = g_stop_requests.load() > 1 ? "interrupted" : e.what();
    }
    progress_.end(label);
    switch (out.status) {
      case StageOutcome::Status::kFailed:
        progress_.log(spdlog::level::err, label + " " + stage.name + " failed: " + out.message);
        break;
      case StageOutcome::Status::kSkipped:
        progress_.log(spdlog::level::info, label + " " + stage.name + ": fresh, skipped");
        break;
      default:
        progress_.log(spdlog::level::info, label + " " + stage.name + ": " +
                                               (out.message.empty() ? "done" : out.message));
    }
    record(out);
    return out.status == StageOutcome::Status::kOk || out.status == StageOutcome::Status::kSkipped;
  }

  void run_phase_for_run(const store::Database& db, const Phase& phase,
                         const store::RunRecord& run) {
    for (const StageEntry* s : phase.stages) {
      if (s->applies && !s->applies(run)) continue;
      if (run_failed(run.run_id)) {
        record({s->name, run.run_id, StageOutcome::Status::kNotRun,
                "not run: " + failed_stage(run.run_id) + " failed"});
        continue;
      }
      if (!run_stage(db, *s, run.run_id)) mark_failed(run.run_id, s->name);
    }
  }

  void run_per_run_phase(const Phase& phase, const std::vector<store::RunRecord>& runs) {
    std::atomic<size_t> next{0};
    const int workers = std::max(1, std::min<int>(options_.jobs, static_cast<int>(runs.size())));
    auto work = [&] {
      // One SQLite connection per thread.
      const store::Database db = store::Database::open_existing(store_path_);
      for (size_t i; (i = next.fetch_add(1)) < runs.size();) run_phase_for_run(db, phase, runs[i]);
    };
    std::vector<std::thread> threads;
    std::vector<std::exception_ptr> errors(workers);
    for (int w = 0; w < workers; ++w)
      threads.emplace_back([&, w] {
        try {
          work();
        } catch (...) {
          errors[w] = std::current_exception();
        }
      });
    for (auto& t : threads) t.join();
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

  std::vector<StageOutcome> outcomes() {
    std::lock_guard lock(mutex_);
    return outcomes_;
  }

 private:
  void record(const StageOutcome& o) {
    std::lock_guard lock(mutex_);
    outcomes_.push_back(o);
  }
  bool run_failed(const std::string& run) {
    std::lock_guard lock(mutex_);
    return failed_.count(run) > 0;
  }
  std::string failed_stage(const std::string& run) {
    std::lock_guard lock(mutex_);
    return failed_[run];
  }
  void mark_failed(const std::string& run, const std::string& stage) {
    std::lock_guard lock(mutex_);
    failed_.emplace(run, stage);
  }

  const std::string store_path_;
  const DriverOptions& options_;
  DriverProgress& progress_;
  std::mutex mutex_;
  std::vector<StageOutcome> outcomes_;
  std::map<std::string, std::string> failed_;  // run → the stage that failed
};
}  // namespace

int DriverResult::failed() const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [](const auto& o) {
    return o.status == StageOutcome::Status::kFailed;
  }));
}

std::string default_store_path(const std::string& manifest_path, const std::string& campaign) {
  return (fs::absolute(manifest_path).parent_path() / (campaign + ".sqlite"))
      .lexically_normal()
      .string();
}

void request_stop() { g_stop_requests.fetch_add(1); }

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void clear_stop_requests() { g_stop_requests.store(0); }

DriverResult run_campaign(const std::string& manifest_arg, const DriverOptions& options,
                          const std::vector<StageEntry>& all_stages) {
  const std::string manifest_path = manifest_file(manifest_arg);
  std::string known;
  for (const auto& s : all_stages) known += (known.empty() ? "" : ", ") + s.name;
  auto is_stage = [&](const std::string& name) {
    return std::any_of(all_stages.begin(), all_stages.end(),
                       [&](const StageEntry& s) { return s.name == name; });
  };
  for (const auto& f : options.force)
    if (f != "all" && !is_stage(f))
      throw InputError("--force", "", "unknown stage '" + f + "' (expected all, " + known + ")");
  if (!options.until.empty() && !is_stage(options.until))
    throw InputError("--until", "",
                     "unknown stage '" + options.until + "' (expected " + known + ")");
  std::vector<StageEntry> stages;
  for (const auto& s : all_stages) {
    stages.push_back(s);
    if (s.name == options.until) break;
  }

  const Manifest manifest = read_manifest(manifest_path, {.require_files = false});
  DriverResult result;
  result.store_path = options.store_path.empty()
                          ? default_store_path(manifest_path, manifest.campaign)
                          : fs::absolute(options.store_path).lexically_normal().string();

  // One writer per store (store_lock.h): a second `windbob run` waits here,
  // then finds the first one's work fresh.
  const store::StoreLock lock =
      store::StoreLock::acquire(result.store_path, [&](const std::string& holder) {
        spdlog::warn("{}: in use by {}; waiting for it to finish", result.store_path, holder);
      });
  const store::Database db = store::Database::open(result.store_path);
  {
    store::Transaction tx(db);
    store::put_campaign(db,
                        {manifest.campaign, fs::absolute(manifest_path).lexically_normal().string(),
                         read_text_file(manifest_path), ""});
    for (const auto& r : manifest.runs) store::put_run(db, run_record(r));
    tx.commit();
  }
  std::vector<store::RunRecord> runs;
  for (const auto& r : manifest.runs) runs.push_back(*store::get_run(db, r.id));

  const bool terminal = options.progress == ProgressStyle::kTerminal ||
                        (options.progress == ProgressStyle::kAuto && isatty(STDERR_FILENO));
  DriverProgress progress(terminal);
  progress.log(spdlog::level::info, "campaign " + manifest.campaign + ": " +
                                        std::to_string(runs.size()) + " runs, store " +
                                        result.store_path + ", " + std::to_string(options.jobs) +
                                        " jobs");
  Campaign campaign(result.store_path, options, progress);
  for (const Phase& phase : phases_of(stages)) {
    if (g_stop_requests.load() > 0) break;
    if (phase.scope == StageScope::kCampaign)
      campaign.run_stage(db, *phase.stages.front(), "");
    else
      campaign.run_per_run_phase(phase, runs);
  }
  result.outcomes = campaign.outcomes();
  result.interrupted = g_stop_requests.load() > 0;
  return result;
}

}  // namespace windbob::campaign
