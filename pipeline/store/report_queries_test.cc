// The report's read calls: whole tables with their SQLite types, restored into a
// fresh store unchanged, and the per-run histories with NULL as NaN.

#include "pipeline/store/report_queries.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

class ReportQueriesTest : public test_support::ScratchDirTest {
 protected:
  std::string path(const std::string& n) const { return (scratch_.path() / n).string(); }
};

RunRecord a_run() {
  RunRecord r;
  r.run_id = "t40";
  r.kind = "wind";
  r.throttle_pct = 40;
  r.video_path = "/v/t40.mp4";
  r.anemometer_m_s = 4.15;
  return r;
}

TEST_F(ReportQueriesTest, DumpKeepsTypesAndNullsInPrimaryKeyOrder) {
  const Database db = Database::open(path("a.sqlite"));
  put_run(db, a_run());
  replace_frames(db, "t40", {{2, 200, 0.0667}, {0, std::nullopt, 0.0}, {1, 100, 1.0 / 30}});
  const TableDump frames = dump_table(db, "frame");
  ASSERT_EQ(frames.columns, (std::vector<std::string>{"run_id", "frame", "pts", "t_s"}));
  ASSERT_EQ(frames.rows.size(), 3u);
  EXPECT_EQ(std::get<std::int64_t>(frames.rows[0][1]), 0);  // ordered by (run_id, frame)
  EXPECT_TRUE(std::holds_alternative<std::monostate>(frames.rows[0][2]));
  EXPECT_EQ(std::get<double>(frames.rows[1][3]), 1.0 / 30);
  EXPECT_EQ(std::get<std::string>(frames.rows[2][0]), "t40");

  const TableDump runs = dump_table(db, "run");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(std::get<double>(runs.rows[0][2]), 40.0);  // throttle_pct is REAL
  EXPECT_THROW(dump_table(db, "no_such_table"), StoreError);
  EXPECT_THROW(dump_table(db, "run; DROP TABLE run"), StoreError);
  EXPECT_TRUE(has_table(db, "kinematics"));
  const auto tables = list_tables(db);
  EXPECT_TRUE(std::is_sorted(tables.begin(), tables.end()));
  EXPECT_EQ(std::count(tables.begin(), tables.end(), "stage_run"), 1);
  EXPECT_EQ(std::count(tables.begin(), tables.end(), "sqlite_sequence"), 0);
}

TEST_F(ReportQueriesTest, InsertRowsRestoresADumpExactly) {
  const Database a = Database::open(path("a.sqlite"));
  put_run(a, a_run());
  insert_rows(a, {"detection",
                  {"run_id", "frame", "t_s", "cx_px", "cy_px", "radius_px", "score", "status"},
                  {{std::string("t40"), std::int64_t{0}, 0.0, 960.25, 692.5, 20.0, 0.9,
                    std::string("ok")},
                   {std::string("t40"), std::int64_t{1}, 1.0 / 30, Cell{}, Cell{}, Cell{}, Cell{},
                    std::string("lost")}}});
  const Database b = Database::open(path("b.sqlite"));
  for (const char* t : {"run", "detection"}) insert_rows(b, dump_table(a, t));
  for (const char* t : {"run", "detection"}) {
    const TableDump x = dump_table(a, t), y = dump_table(b, t);
    EXPECT_EQ(x.columns, y.columns);
    EXPECT_EQ(x.rows, y.rows) << t;
  }
  const PixelTrack p = read_pixel_track(b, "t40");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.cx_px[0], 960.25);
  EXPECT_TRUE(std::isnan(p.cx_px[1]));
  EXPECT_EQ(p.status[1], "lost");
  EXPECT_EQ(count_run_data(b, "t40").detections, 2);
  EXPECT_EQ(count_run_data(b, "t40").angles, 0);
  EXPECT_FALSE(read_image_reference(b, "t40"));
  EXPECT_EQ(read_angle_track(b, "t40").size(), 0u);

  TableDump bad{"detection", {"run_id", "frame"}, {{std::string("t40")}}};
  EXPECT_THROW(insert_rows(b, bad), StoreError);
}

}  // namespace
}  // namespace windbob::store
