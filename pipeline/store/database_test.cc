#include "pipeline/store/database.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/schema_sql.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/store/table_rebuild.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

class StoreTest : public test_support::ScratchDirTest {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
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
    Database old = Database::open_at_version(file, 6);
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
        "residual_rms_m_s) VALUES ('ekf', 10, 2, 0.1, 0, 0);";
    old.exec(rows);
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
    Database old = Database::open_at_version(file, 8);
    const char* rows =
        "INSERT INTO run (run_id, kind, video_path, throttle_pct) VALUES ('w30', 'wind', "
        "'/v/w30.mp4', 30);"
        "INSERT INTO summary (run_id, model, method, window_s, t_begin_s, t_end_s, mean_m_s, n) "
        "VALUES ('w30', 'base', 'ekf', 10, 2, 12, 2.5, 301);";
    old.exec(rows);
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

// ---- Rebuilt tables (table_rebuild.h) ----

struct Column {
  std::string type;
  bool not_null;
  std::string default_value;
  int key_position;  // 0: not in the primary key
};

std::map<std::string, Column> columns(const Database& db, const std::string& table) {
  std::map<std::string, Column> out;
  Statement st =
      db.query("SELECT name, type, \"notnull\", dflt_value, pk FROM pragma_table_info(?)", table);
  while (st.step())
    out[st.column_text(0)] = {st.column_text(1), st.column_int(2) != 0,
                              st.column_optional_text(3).value_or(""),
                              static_cast<int>(st.column_int(4))};
  return out;
}

std::vector<std::string> key(const Database& db, const std::string& table) {
  std::map<int, std::string> by_position;
  for (const auto& [name, c] : columns(db, table))
    if (c.key_position > 0) by_position[c.key_position] = name;
  std::vector<std::string> out;
  for (const auto& [position, name] : by_position) out.push_back(name);
  return out;
}

// What the rebuilds must give a new store: the keys the estimate stages
// write by, the model column every row names, and the widened CHECKs.
TEST_F(StoreTest, ANewStoreHasTheModelInEveryEstimateKey) {
  Database db = Database::open(path("new.sqlite"));
  using Key = std::vector<std::string>;
  EXPECT_EQ(key(db, "estimate"), (Key{"run_id", "model", "method", "frame"}));
  EXPECT_EQ(key(db, "estimate_info"), (Key{"run_id", "model", "method"}));
  EXPECT_EQ(key(db, "summary"), (Key{"run_id", "model", "method"}));
  EXPECT_EQ(key(db, "calibration"), (Key{"model", "method"}));
  for (const char* table : {"estimate", "estimate_info", "summary", "calibration"}) {
    const auto c = columns(db, table);
    ASSERT_EQ(c.count("model"), 1u) << table;
    EXPECT_TRUE(c.at("model").not_null) << table;
    EXPECT_EQ(c.at("model").default_value, "'base'") << table;
    // A key column is never NULL, also where the key used to be on the column.
    EXPECT_TRUE(c.at("method").not_null) << table;
  }
  // The summary's uncertainty columns follow the columns it had.
  Statement order = db.query("SELECT name FROM pragma_table_info('summary') ORDER BY cid");
  std::vector<std::string> names;
  while (order.step()) names.push_back(order.column_text(0));
  ASSERT_GE(names.size(), 16u);
  EXPECT_EQ(names[1], "model");
  EXPECT_EQ(names[11], "anemometer_n");
  EXPECT_EQ(names[12], "u_scatter_m_s");
}

TEST_F(StoreTest, WidenedChecksAdmitTheNewValueAndStillRefuseOthers) {
  Database db = Database::open(path("new.sqlite"));
  db.exec("INSERT INTO run (run_id, kind, video_path) VALUES ('w30', 'wind', '/v.mp4')");
  db.exec("INSERT INTO detection (run_id, frame, t_s, status) VALUES ('w30', 0, 0, 'corrupt')");
  EXPECT_THROW(
      db.exec("INSERT INTO detection (run_id, frame, t_s, status) VALUES ('w30', 1, 0, 'smudged')"),
      StoreError);
  db.exec(
      "INSERT INTO discrepancy (step, effect, rms_before_rad, rms_after_rad, verdict, message) "
      "VALUES (1, 'none', 1, 1, 'unexplained', '')");
  EXPECT_THROW(db.exec(
                   "INSERT INTO discrepancy (step, effect, rms_before_rad, rms_after_rad, verdict, "
                   "message) VALUES (2, 'none', 1, 1, 'perhaps', '')"),
               StoreError);
  // A CHECK the rebuild did not touch is kept.
  EXPECT_THROW(db.exec("INSERT INTO estimate (run_id, method, frame, t_s) VALUES ('w30', 'guess', "
                       "0, 0)"),
               StoreError);
}

// A store of version 5 goes through every rebuild; its rows survive each.
TEST_F(StoreTest, AnOlderStoreKeepsItsRowsThroughEveryRebuild) {
  const std::string file = path("v5.sqlite");
  {
    Database old = Database::open_at_version(file, 5);
    old.exec(
        "INSERT INTO run (run_id, kind, video_path) VALUES ('w30', 'wind', '/v.mp4');"
        "INSERT INTO detection (run_id, frame, t_s, cx_px, cy_px, status) "
        "VALUES ('w30', 3, 0.1, 12.5, 40.25, 'ok');"
        "INSERT INTO discrepancy (step, effect, rms_before_rad, rms_after_rad, verdict, message) "
        "VALUES (1, 'wind_shear', 2e-3, 1e-3, 'added', 'fits');"
        "INSERT INTO calibration (method, window_s, n_runs, slope_m_s_per_pct, intercept_m_s, "
        "residual_rms_m_s) VALUES ('ekf', 10, 3, 0.1, 0.5, 0.01);");
  }
  Database db = Database::open(file);
  EXPECT_EQ(db.schema_version(), Database::latest_schema_version());
  EXPECT_EQ(db.integrity_check(), "ok");
  Statement d = db.prepare("SELECT frame, cx_px, cy_px, status FROM detection");
  ASSERT_TRUE(d.step());
  EXPECT_EQ(d.column_int(0), 3);
  EXPECT_DOUBLE_EQ(d.column_double(1), 12.5);
  EXPECT_DOUBLE_EQ(d.column_double(2), 40.25);
  EXPECT_EQ(d.column_text(3), "ok");
  EXPECT_FALSE(d.step());
  Statement v = db.prepare("SELECT effect, verdict, rms_after_rad FROM discrepancy");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.column_text(0), "wind_shear");
  EXPECT_EQ(v.column_text(1), "added");
  EXPECT_DOUBLE_EQ(v.column_double(2), 1e-3);
  Statement c = db.prepare("SELECT model, method, intercept_m_s FROM calibration");
  ASSERT_TRUE(c.step());
  EXPECT_EQ(c.column_text(0), "base");
  EXPECT_EQ(c.column_text(1), "ekf");
  EXPECT_DOUBLE_EQ(c.column_double(2), 0.5);
  // The foreign key survived the rebuild: deleting the run deletes its frames.
  db.exec("DELETE FROM run WHERE run_id = 'w30'");
  Statement n = db.prepare("SELECT count(*) FROM detection");
  ASSERT_TRUE(n.step());
  EXPECT_EQ(n.column_int(0), 0);
}

// An edit that cannot find what it changes names the table and leaves it as it was.
TEST_F(StoreTest, AnEditThatFindsNothingFailsAndChangesNothing) {
  Database db = Database::open(path("new.sqlite"));
  db.exec("CREATE TABLE note (\n  run_id TEXT NOT NULL,\n  body TEXT,\n  PRIMARY KEY (run_id)\n)");
  db.exec("INSERT INTO note VALUES ('w30', 'kept')");
  {
    Transaction tx(db);
    try {
      rebuild_table(db, "note", add_key_column("model TEXT NOT NULL DEFAULT 'base'", "method"));
      ADD_FAILURE() << "no column 'method' to place the key before";
    } catch (const StoreError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot rebuild table 'note'"), std::string::npos)
          << e.what();
    }
    EXPECT_THROW(rebuild_table(db, "note", admit_check_value("body", "'x'")), StoreError);
    EXPECT_THROW(rebuild_table(db, "missing", admit_check_value("body", "'x'")), StoreError);
  }
  EXPECT_EQ(key(db, "note"), (std::vector<std::string>{"run_id"}));
  Statement st = db.prepare("SELECT body FROM note");
  ASSERT_TRUE(st.step());
  EXPECT_EQ(st.column_text(0), "kept");
}

TEST_F(StoreTest, AKeyOnTheColumnBecomesATableKeyWithTheNewColumnFirst) {
  Database db = Database::open(path("new.sqlite"));
  db.exec("CREATE TABLE rate (\n  method TEXT PRIMARY KEY,\n  value REAL  -- (m/s)\n)");
  db.exec("INSERT INTO rate VALUES ('ekf', 2.5)");
  rebuild_table(db, "rate", add_key_column("model TEXT NOT NULL DEFAULT 'base'", "method"));
  EXPECT_EQ(key(db, "rate"), (std::vector<std::string>{"model", "method"}));
  db.exec("INSERT INTO rate VALUES ('base + drag', 'ekf', 2.6)");
  EXPECT_THROW(db.exec("INSERT INTO rate VALUES ('base', 'ekf', 2.7)"), StoreError);
  EXPECT_THROW(db.exec("INSERT INTO rate (model, value) VALUES ('x', 1)"), StoreError);
}

}  // namespace
}  // namespace windbob::store
