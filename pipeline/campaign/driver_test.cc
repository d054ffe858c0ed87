#include "pipeline/campaign/driver.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/video/test_clip.h"
#include "pipeline/video/test_files.h"

namespace windbob::campaign {
namespace {

using video::testing::ScratchDir;
using Status = StageOutcome::Status;

// A small campaign: a free swing with a wide arc and two wind runs, as clips.
Manifest write_campaign(const ScratchDir& dir, int n_frames = 45) {
  Manifest m;
  m.campaign = "drv";
  m.apparatus.string_length_m = 0.60;
  const struct {
    const char* id;
    RunKind kind;
    double amplitude_rad;
  } runs[] = {{"free", RunKind::kFreeSwing, 1.2},
              {"w30", RunKind::kWind, 0.15},
              {"w50", RunKind::kWind, 0.3}};
  for (const auto& r : runs) {
    video::testing::ClipSpec s;
    s.width = 320, s.height = 180, s.n_frames = n_frames, s.radius_px = 9;
    s.centre_px = video::testing::pendulum_path({160, 20}, 130, r.amplitude_rad, 1.4, 0.5);
    video::testing::write_mp4(s, dir / (std::string(r.id) + ".mp4"));
    Run run;
    run.id = r.id;
    run.kind = r.kind;
    if (r.kind == RunKind::kWind) run.throttle_pct = r.amplitude_rad * 200;
    run.video = dir / (std::string(r.id) + ".mp4");
    m.runs.push_back(run);
  }
  write_manifest(m, dir / "manifest.json");
  return m;
}

std::vector<StageEntry> stages_named(const std::vector<std::string>& names) {
  std::vector<StageEntry> out;
  for (const auto& s : driver_stages())
    if (std::find(names.begin(), names.end(), s.name) != names.end()) out.push_back(s);
  return out;
}

int count(const DriverResult& r, Status s) {
  return static_cast<int>(std::count_if(r.outcomes.begin(), r.outcomes.end(),
                                        [&](const StageOutcome& o) { return o.status == s; }));
}

// Every result table of a store as text, without the bookkeeping that
// legitimately differs between runs of the driver (stage_run, times).
std::string store_content(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::vector<std::string> tables;
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db,
                     "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT IN "
                     "('stage_run', 'sqlite_sequence') ORDER BY name",
                     -1, &st, nullptr);
  while (sqlite3_step(st) == SQLITE_ROW)
    tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)));
  sqlite3_finalize(st);
  std::string out;
  for (const auto& t : tables) {
    out += "== " + t + "\n";
    sqlite3_prepare_v2(db, ("SELECT * FROM " + t + " ORDER BY 1, 2, 3").c_str(), -1, &st, nullptr);
    while (sqlite3_step(st) == SQLITE_ROW) {
      for (int c = 0; c < sqlite3_column_count(st); ++c) {
        const std::string name = sqlite3_column_name(st, c);
        if (name == "updated_at" || name.find("fit_id") != std::string::npos ||
            name.find("stage_run") != std::string::npos)
          continue;  // times and ids of bookkeeping rows
        const unsigned char* v = sqlite3_column_text(st, c);
        out += (v ? reinterpret_cast<const char*>(v) : "NULL") + std::string("|");
      }
      out += "\n";
    }
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return out;
}

TEST(Driver, RunsEveryRunSkipsFreshStagesAndForces) {
  ScratchDir dir;
  const Manifest m = write_campaign(dir);
  DriverOptions o;
  o.jobs = 2;
  o.progress = ProgressStyle::kLog;
  const auto stages = stages_named({"decode"});
  const DriverResult first = run_campaign(dir / "manifest.json", o, stages);
  EXPECT_TRUE(first.ok());
  EXPECT_EQ(first.store_path, default_store_path(dir / "manifest.json", "drv"));
  EXPECT_EQ(first.store_path, dir / "drv.sqlite");
  EXPECT_EQ(count(first, Status::kOk), 3);
  {
    const auto db = store::Database::open_existing(first.store_path);
    EXPECT_EQ(store::get_campaign(db)->name, "drv");
    for (const auto& r : m.runs) {
      EXPECT_EQ(store::get_frames(db, r.id).size(), 45u) << r.id;
      EXPECT_EQ(store::get_run(db, r.id)->video->n_frames, 45);
    }
  }
  const DriverResult second = run_campaign(dir / "manifest.json", o, stages);
  EXPECT_TRUE(second.ok());
  EXPECT_EQ(count(second, Status::kSkipped), 3);
  o.force = {"decode"};
  const DriverResult forced = run_campaign(dir / "manifest.json", o, stages);
  EXPECT_EQ(count(forced, Status::kOk), 3);
  o.force = {"all"};
  EXPECT_EQ(count(run_campaign(dir / "manifest.json", o, stages), Status::kOk), 3);
  o.force = {"decoder"};
  EXPECT_THROW(run_campaign(dir / "manifest.json", o, stages), InputError);
  // --until cuts the table after the named stage.
  o.force = {"all"};
  o.until = "decode";
  const DriverResult until = run_campaign(dir / "manifest.json", o);
  EXPECT_EQ(until.outcomes.size(), 3u);
  for (const auto& out : until.outcomes) EXPECT_EQ(out.stage, "decode");
  o.until = "nonsense";
  EXPECT_THROW(run_campaign(dir / "manifest.json", o), InputError);
}

TEST(Driver, ATruncatedVideoFailsOnlyItsRun) {
  ScratchDir dir;
  write_campaign(dir);
  DriverOptions o;
  o.jobs = 2;
  o.store_path = dir / "elsewhere.sqlite";
  o.progress = ProgressStyle::kLog;
  const auto stages = stages_named({"decode"});
  ASSERT_TRUE(run_campaign(dir / "manifest.json", o, stages).ok());
  // w30's video is replaced by a truncated copy of a longer clip.
  video::testing::ClipSpec s;
  s.width = 320, s.height = 180, s.n_frames = 90;
  s.centre_px = [](double) { return cv::Point2d(160, 150); };
  video::testing::write_mp4(s, dir / "long.mp4", 16, true);
  video::testing::truncate_copy(dir / "long.mp4", dir / "w30.mp4", 0.5);
  const DriverResult r = run_campaign(dir / "manifest.json", o, stages);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.failed(), 1);
  for (const auto& out : r.outcomes) {
    if (out.run_id == "w30") {
      EXPECT_EQ(out.status, Status::kFailed);
      EXPECT_NE(out.message.find("w30.mp4"), std::string::npos) << out.message;
    } else {
      EXPECT_EQ(out.status, Status::kSkipped) << out.run_id;
    }
  }
  const auto db = store::Database::open_existing(o.store_path);
  EXPECT_EQ(store::get_frames(db, "free").size(), 45u);  // other runs intact
}

// Runs WINDBOB_BIN with args in a child, its standard error to stderr_path.
pid_t spawn_windbob(const std::vector<std::string>& args,
                    const std::string& stderr_path = "/dev/null") {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    const std::string bin = WINDBOB_BIN;
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen(stderr_path.c_str(), "w", stderr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// SIGKILL at several moments, rerun each time: the store ends up holding the
// same results as one uninterrupted run.
TEST(Driver, KilledAndRerunGivesTheSameStoreAsAnUninterruptedRun) {
  ScratchDir dir;
  write_campaign(dir, 90);
  const std::string manifest = dir / "manifest.json";
  const int reference_exit =
      wait_exit(spawn_windbob({"run", manifest, "--store", dir / "ref.sqlite", "--jobs", "2"}));
  const std::string reference = store_content(dir / "ref.sqlite");
  ASSERT_NE(reference.find("== frame"), std::string::npos);
  for (int delay_ms : {30, 120, 300}) {
    const std::string store = dir / ("killed" + std::to_string(delay_ms) + ".sqlite");
    const pid_t pid = spawn_windbob({"run", manifest, "--store", store, "--jobs", "2"});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    wait_exit(pid);
    EXPECT_EQ(wait_exit(spawn_windbob({"run", manifest, "--store", store, "--jobs", "2"})),
              reference_exit);
    EXPECT_EQ(store_content(store), reference) << "killed after " << delay_ms << " ms";
  }
}

// SIGINT (the README: Ctrl-C stops cleanly, a rerun picks up where it
// stopped): the running stage finishes, nothing new starts, `windbob run`
// exits 130 saying so, and a rerun ends as one uninterrupted run does, with
// the same exit status and the same store.
TEST(Driver, InterruptStopsCleanlyAndRerunCompletes) {
  ScratchDir dir;
  write_campaign(dir, 90);
  const std::string manifest = dir / "manifest.json";
  const int reference_exit =
      wait_exit(spawn_windbob({"run", manifest, "--store", dir / "ref.sqlite", "--jobs", "1"}));
  const std::string reference = store_content(dir / "ref.sqlite");
  const size_t reference_stage_runs =
      store::list_stage_runs(store::Database::open_existing(dir / "ref.sqlite")).size();

  const std::string store_path = dir / "s.sqlite";
  const pid_t pid = spawn_windbob({"run", manifest, "--store", store_path, "--jobs", "1"},
                                  dir / "interrupted.log");
  // Once the store exists the driver is at work (and its handlers installed).
  // Wait long: on a loaded machine start-up alone can take over a second, and a
  // SIGINT before the handlers would kill it by default action (exit −2). One
  // job over three runs of seven stages: far from done 20 ms in.
  for (int i = 0; i < 15000 && !std::filesystem::exists(store_path); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(std::filesystem::exists(store_path)) << "windbob run made no store in 30 s";
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  const int code = wait_exit(pid);
  const std::string log = [&] {
    std::ifstream in(dir / "interrupted.log");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_EQ(code, 130) << log;
  EXPECT_NE(log.find("interrupted; rerun to continue"), std::string::npos) << log;
  {
    const auto runs = store::list_stage_runs(store::Database::open_existing(store_path));
    for (const auto& s : runs)
      EXPECT_NE(s.status, "running") << s.stage << ": the running stage was not finished";
    EXPECT_LT(runs.size(), reference_stage_runs) << "every stage ran despite the interrupt";
  }

  EXPECT_EQ(wait_exit(spawn_windbob({"run", manifest, "--store", store_path, "--jobs", "1"})),
            reference_exit);
  EXPECT_EQ(store_content(store_path), reference);
  for (const auto& s : store::list_stage_runs(store::Database::open_existing(store_path)))
    EXPECT_NE(s.status, "running") << s.stage;
}

}  // namespace
}  // namespace windbob::campaign
