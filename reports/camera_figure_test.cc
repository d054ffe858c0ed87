// The calibration figure: drawn only when the store holds a calibration, from
// exactly the stored per-view errors and detected corners.

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/store/camera.h"
#include "reports/report.h"
#include "reports/test_store.h"
#include "tests/support/scratch_dir.h"

namespace windbob::reports {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<double>> block_rows(const fs::path& file, int index) {
  std::ifstream f(file);
  std::vector<std::vector<double>> rows;
  int block = 0, blank = 0;
  for (std::string line; std::getline(f, line);) {
    if (line.empty()) {
      if (++blank == 2) ++block;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || block != index) continue;
    std::istringstream in(line);
    std::vector<double> row;
    for (std::string v; in >> v;) row.push_back(std::strtod(v.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

TEST(CameraFigure, DrawnFromTheStoredCalibrationOnlyWhenThereIsOne) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  const std::string store_path = (dir / "c.sqlite").string();
  testing::build_test_store(store_path);
  const store::Database db = store::Database::open_existing(store_path);
  ReportOptions options;
  options.out_dir = dir / "report0";
  const ReportResult before = run_report(db, options);
  EXPECT_FALSE(fs::exists(before.dir / "figures" / "camera_calibration.dat"));

  store::CameraRecord cam;
  cam.created_at = "2026-12-16T20:00:00Z";
  cam.source = "board.mp4";
  cam.image_width_px = 640;
  cam.image_height_px = 360;
  cam.fx_px = cam.fy_px = 554.7;
  cam.cx_px = 320;
  cam.cy_px = 180;
  cam.distortion = {-0.3, 0.1, 1e-3, 1e-3};
  cam.rms_px = 0.09;
  cam.board_json = R"({"pattern":"chessboard"})";
  cam.n_frames = 4;
  cam.n_views = 3;
  std::vector<store::CameraViewRecord> views;
  for (int v = 0; v < 3; ++v)
    views.push_back(
        {v, std::to_string(v), 0.05 + 0.02 * v, {{10.0 + v, 20.0}, {600.0, 340.0 - v}}});
  {
    store::Transaction tx(db);
    store::insert_camera_calibration(db, cam, views);
    tx.commit();
  }
  options.out_dir = dir / "report1";
  const ReportResult r = run_report(db, options);
  EXPECT_EQ(r.figures_drawn, before.figures_drawn + 1);
  const fs::path dat = r.dir / "figures" / "camera_calibration.dat";
  ASSERT_TRUE(fs::exists(dat));
  const auto rms = block_rows(dat, 0), corners = block_rows(dat, 1);
  ASSERT_EQ(rms.size(), 3u);
  for (int v = 0; v < 3; ++v) EXPECT_NEAR(rms[v][1], 0.05 + 0.02 * v, 1e-12);
  ASSERT_EQ(corners.size(), 6u);
  EXPECT_DOUBLE_EQ(corners[2][0], 11.0);
  EXPECT_DOUBLE_EQ(corners[5][1], 338.0);
  std::ifstream html(r.index_html);
  std::stringstream text;
  text << html.rdbuf();
  EXPECT_NE(text.str().find("camera_calibration.png"), std::string::npos);
  // Two corners in opposite cells: 2 of 100 cells reached.
  EXPECT_NE(text.str().find("they reach 2 of 100 cells"), std::string::npos);
}

}  // namespace
}  // namespace windbob::reports
