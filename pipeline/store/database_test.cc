#include "pipeline/store/database.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/schema_sql.h"
#include "pipeline/store/stage_runs.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("windbob_store_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(StoreTest, NewStoreIsMigratedToTheLatestVersionInWalMode) {
  Database db = Database::open(path("a.sqlite"));
  EXPECT_EQ(db.schema_version(), Database::latest_schema_version());
  EXPECT_GE(Database::latest_schema_version(), 1);
  Statement st = db.prepare("PRAGMA journal_mode");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_text(0), "wal");
  Statement fk = db.prepare("PRAGMA foreign_keys");
  ASSERT_TRUE(fk.step());
  EXPECT_EQ(fk.column_int(0), 1);
}

TEST_F(StoreTest, MigrationsAscendFromOne) {
  int previous = 0;
  ASSERT_FALSE(schema_migrations().empty());
  EXPECT_EQ(schema_migrations().front().version, 1);
  for (const SchemaMigration& m : schema_migrations()) {
    EXPECT_GT(m.version, previous) << m.name;
    previous = m.version;
  }
}

// A store written before estimates named their model: its rows survive the
// migration as the base model's.
TEST_F(StoreTest, EstimatesOfAnOlderStoreBecomeTheBaseModel) {
  const std::string file = path("old.sqlite");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
    for (const SchemaMigration& m : schema_migrations())
      if (m.version <= 6) {
        ASSERT_EQ(sqlite3_exec(raw, m.sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << m.name;
      }
    const char* rows =
        "INSERT INTO run (run_id, kind, video_path) VALUES ('w30', 'wind', '/v/w30.mp4');"
        "INSERT INTO estimate (run_id, method, frame, t_s, wind_m_s) VALUES ('w30', 'ekf', 0, 0, "
        "2.5);"
        "INSERT INTO estimate_info (run_id, method, params_json, options_json, n_frames, "
        "n_estimates, "
        "n_outliers) VALUES ('w30', 'ekf', '{}', '{}', 1, 1, 0);"
        "INSERT INTO summary (run_id, method, window_s, t_begin_s, t_end_s, mean_m_s, n) "
        "VALUES ('w30', 'ekf', 10, 0, 10, 2.5, 1);"
        "INSERT INTO calibration (method, window_s, n_runs, slope_m_s_per_pct, intercept_m_s, "
        "residual_rms_m_s) VALUES ('ekf', 10, 2, 0.1, 0, 0);"
        "PRAGMA user_version = 6;";
    ASSERT_EQ(sqlite3_exec(raw, rows, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(raw);
    sqlite3_close(raw);
  }
  Database db = Database::open(file);
  EXPECT_EQ(db.schema_version(), Database::latest_schema_version());
  for (const char* table : {"estimate", "estimate_info", "summary", "calibration"}) {
    Statement st =
        db.prepare(std::string("SELECT model, count(*) FROM ") + table + " GROUP BY model");
    ASSERT_TRUE(st.step()) << table;
    EXPECT_EQ(st.column_text(0), "base") << table;
    EXPECT_EQ(st.column_int(1), 1) << table;
    EXPECT_FALSE(st.step()) << table;
  }
}

// A summary of a version-8 store keeps its numbers; where its window came
// from is unknown (NULL), and it is not marked short.
TEST_F(StoreTest, SummariesOfAVersion8StoreGainAnUnknownSettling) {
  const std::string file = path("v8.sqlite");
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
    for (const SchemaMigration& m : schema_migrations())
      if (m.version <= 8) {
        ASSERT_EQ(sqlite3_exec(raw, m.sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << m.name;
      }
    const char* rows =
        "INSERT INTO run (run_id, kind, video_path, throttle_pct) VALUES ('w30', 'wind', "
        "'/v/w30.mp4', 30);"
        "INSERT INTO summary (run_id, model, method, window_s, t_begin_s, t_end_s, mean_m_s, n) "
        "VALUES ('w30', 'base', 'ekf', 10, 2, 12, 2.5, 301);"
        "PRAGMA user_version = 8;";
    ASSERT_EQ(sqlite3_exec(raw, rows, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(raw);
    sqlite3_close(raw);
  }
  Database db = Database::open(file);
  EXPECT_EQ(db.schema_version(), Database::latest_schema_version());
  const auto s = list_summaries(db);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(*s[0].mean_m_s, 2.5);
  EXPECT_DOUBLE_EQ(s[0].t_begin_s, 2);
  EXPECT_FALSE(s[0].settle_s);
  EXPECT_FALSE(s[0].coverage);
  EXPECT_FALSE(s[0].window_short);
  // The new columns round-trip.
  SummaryRecord r = s[0];
  r.settle_s = 5.25;
  r.coverage = 0.27;
  r.window_short = true;
  replace_summaries(db, {r}, {});
  const auto back = list_summaries(db);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_DOUBLE_EQ(*back[0].settle_s, 5.25);
  EXPECT_DOUBLE_EQ(*back[0].coverage, 0.27);
  EXPECT_TRUE(back[0].window_short);
}

TEST_F(StoreTest, DeletingARunCascadesToItsRows) {
  Database db = Database::open(path("a.sqlite"));
  put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  replace_frames(db, "free", {{0, 0, 0.0}});
  db.exec("DELETE FROM run WHERE run_id = 'free'");
  EXPECT_TRUE(get_frames(db, "free").empty());
}

TEST_F(StoreTest, ReopeningKeepsDataAndDoesNotRemigrate) {
  {
    Database db = Database::open(path("a.sqlite"));
    put_run(db, {"t40", "wind", 40.0, "/v/t40.mp4", std::nullopt, 4.1, std::nullopt, std::nullopt});
  }
  Database db = Database::open(path("a.sqlite"));
  const auto r = get_run(db, "t40");
  ASSERT_TRUE(r);
  EXPECT_EQ(*r->throttle_pct, 40.0);
  EXPECT_EQ(*r->anemometer_m_s, 4.1);
}

TEST_F(StoreTest, WindRunsAreListedByThrottleWithoutTheFreeSwing) {
  Database db = Database::open(path("a.sqlite"));
  put_run(db, {"t60", "wind", 60.0, "/v/t60.mp4", {}, {}, {}, {}});
  put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  put_run(db, {"t20", "wind", 20.0, "/v/t20.mp4", {}, {}, {}, {}});
  std::vector<std::string> ids;
  for (const RunRecord& r : list_wind_runs(db)) ids.push_back(r.run_id);
  EXPECT_EQ(ids, (std::vector<std::string>{"t20", "t60"}));
  EXPECT_EQ(list_runs(db).size(), 3u);
}

TEST_F(StoreTest, StoreFromANewerWindbobIsRefused) {
  {
    Database db = Database::open(path("a.sqlite"));
    db.exec("PRAGMA user_version = 999");
  }
  try {
    Database::open(path("a.sqlite"));
    FAIL() << "expected a StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer windbob"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a.sqlite"), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, OpenExistingRefusesAMissingFile) {
  EXPECT_THROW(Database::open_existing(path("missing.sqlite")), StoreError);
  EXPECT_FALSE(fs::exists(path("missing.sqlite")));
}

TEST_F(StoreTest, TransactionNotCommittedLeavesThePreviousState) {
  Database db = Database::open(path("a.sqlite"));
  put_run(db, {"free", "free_swing", std::nullopt, "/v/free.mp4", {}, {}, {}, {}});
  replace_frames(db, "free", {{0, 0, 0.0}, {1, 512, 1 / 30.0}});
  try {
    Transaction tx(db);
    replace_frames(db, "free", {{0, 0, 0.0}});
    throw std::runtime_error("crash halfway");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(get_frames(db, "free").size(), 2u);
  {
    Transaction tx(db);
    replace_frames(db, "free", {{0, 0, 0.0}, {1, 512, 0.033}, {2, 1024, 0.066}});
    tx.commit();
  }
  const auto f = get_frames(db, "free");
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(*f[2].pts, 1024);
  EXPECT_DOUBLE_EQ(f[2].t_s, 0.066);
}

TEST_F(StoreTest, ChangingTheVideoClearsStaleDecodeInfo) {
  Database db = Database::open(path("a.sqlite"));
  put_run(db, {"t20", "wind", 20.0, "/v/a.mp4", {}, {}, {}, {}});
  set_video_info(db, "t20", {30.0, 1920, 1080, 1800, 60.0, "h264", "abc"});
  put_run(db, {"t20", "wind", 20.0, "/v/a.mp4", {}, {}, {}, {}});
  ASSERT_TRUE(get_run(db, "t20")->video);
  EXPECT_EQ(get_run(db, "t20")->video->n_frames, 1800);
  put_run(db, {"t20", "wind", 20.0, "/v/b.mp4", {}, {}, {}, {}});
  EXPECT_FALSE(get_run(db, "t20")->video);
}

TEST_F(StoreTest, RunsListFreeSwingFirstThenByThrottle) {
  Database db = Database::open(path("a.sqlite"));
  put_run(db, {"t50", "wind", 50.0, "/v/5.mp4", {}, {}, {}, {}});
  put_run(db, {"t20", "wind", 20.0, "/v/2.mp4", {}, {}, {}, {}});
  put_run(db, {"free", "free_swing", {}, "/v/f.mp4", {}, {}, {}, {}});
  const auto runs = list_runs(db);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].run_id, "free");
  EXPECT_EQ(runs[1].run_id, "t20");
  EXPECT_EQ(runs[2].run_id, "t50");
  EXPECT_THROW(put_run(db, {"x", "banana", {}, "/v", {}, {}, {}, {}}), StoreError);
}

TEST_F(StoreTest, StageFreshnessFollowsHashAndCodeVersion) {
  Database db = Database::open(path("a.sqlite"));
  EXPECT_FALSE(stage_is_fresh(db, "track", std::string("t20"), "h1", "v1"));
  const auto id = begin_stage_run(db, "track", std::string("t20"), "h1", "v1");
  EXPECT_FALSE(stage_is_fresh(db, "track", std::string("t20"), "h1", "v1"));  // still running
  finish_stage_run(db, id, "ok", "1800 frames", 512.0);
  EXPECT_TRUE(stage_is_fresh(db, "track", std::string("t20"), "h1", "v1"));
  EXPECT_FALSE(stage_is_fresh(db, "track", std::string("t20"), "h2", "v1"));
  EXPECT_FALSE(stage_is_fresh(db, "track", std::string("t20"), "h1", "v2"));
  EXPECT_FALSE(stage_is_fresh(db, "track", std::string("t30"), "h1", "v1"));
  EXPECT_FALSE(stage_is_fresh(db, "track", std::nullopt, "h1", "v1"));
  const auto failed = begin_stage_run(db, "track", std::string("t20"), "h2", "v1");
  finish_stage_run(db, failed, "failed", "truncated video");
  // A later failure does not hide the last good run.
  EXPECT_TRUE(stage_is_fresh(db, "track", std::string("t20"), "h1", "v1"));
  const auto all = list_stage_runs(db);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].status, "ok");
  EXPECT_EQ(*all[0].frames_per_s, 512.0);
  EXPECT_EQ(all[1].status, "failed");
  EXPECT_EQ(*all[1].message, "truncated video");
}

TEST_F(StoreTest, TwoConnectionsWriteSideBySide) {
  Database a = Database::open(path("a.sqlite"));
  Database b = Database::open(path("a.sqlite"));
  put_run(a, {"r1", "wind", 10.0, "/v/1", {}, {}, {}, {}});
  {
    Transaction tx(b);
    put_run(b, {"r2", "wind", 20.0, "/v/2", {}, {}, {}, {}});
    tx.commit();
  }
  EXPECT_EQ(list_runs(a).size(), 2u);
}

}  // namespace
}  // namespace windbob::store
