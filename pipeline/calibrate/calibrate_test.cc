// windbob-calibrate against the generator's truth: a chessboard video rendered
// through a strongly distorting synthetic lens must give back its focal length,
// principal point and distortion, with sub-0.3 px reprojection error.

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

#include "datasets/calibration_board.h"
#include "datasets/generate.h"
#include "pipeline/calibrate/run_calibrate.h"
#include "pipeline/config/calibration_file.h"
#include "pipeline/core/error.h"
#include "pipeline/store/camera.h"
#include "pipeline/store/database.h"

namespace windbob::calibrate {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("windbob_calibrate_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

synth::PinholeCamera webcam_640x360() {
  synth::CampaignSpec spec;
  spec.scale = 1.0 / 3.0;
  spec.lens_distortion.k1 = -0.3;
  spec.lens_distortion.k2 = 0.1;
  spec.lens_distortion.p1 = 1e-3;
  spec.lens_distortion.p2 = 1e-3;
  return synth::campaign_camera(spec);
}

TEST(Calibrate, RecoversTheSyntheticLensFromItsBoardVideo) {
  const fs::path dir = temp_dir("board");
  const synth::PinholeCamera cam = webcam_640x360();
  synth::BoardSpec board;
  board.seed = 7;
  board.supersample = 3;  // 9 sub-pixels: corners good to ~0.1 px, half the time of 16
  synth::EncoderOptions encoder;
  encoder.crf = 15;  // as windbob-synth --calibration-board films it
  const auto truth = synth::render_board_video(cam, board, (dir / "board.mp4").string(), encoder);
  const fs::path store_path = dir / "c.sqlite";
  store::Database::open(store_path.string());

  CalibrateOptions opt;
  opt.input = (dir / "board.mp4").string();
  opt.output_file = (dir / "camera.yml").string();
  opt.store = store_path.string();
  opt.board.inner_cols = board.inner_cols;
  opt.board.inner_rows = board.inner_rows;
  opt.board.square_m = board.square_m;
  const CalibrateOutcome out = run_calibrate(opt);
  std::cout << out.report;
  const campaign::CameraCalibration& c = out.result.camera;

  EXPECT_EQ(out.frames_read, board.views);
  // The detector misses a few steep, far boards in the frame's corners.
  EXPECT_GE(out.views.size(), 34u);
  EXPECT_LE(*c.rms_px, 0.3);
  // Tolerances: several times what ~36 views of corners good to ~0.1 px give
  // (errors measured on two seeds: f 0.06–0.13 %, c 0.1–0.6 px, k1 3e-4, k2 5e-4).
  EXPECT_NEAR(c.fx_px, cam.focal_px, 0.005 * cam.focal_px);
  EXPECT_NEAR(c.fy_px, cam.focal_px, 0.005 * cam.focal_px);
  EXPECT_NEAR(c.cx_px, cam.principal_px.x(), 2.0);
  EXPECT_NEAR(c.cy_px, cam.principal_px.y(), 2.0);
  ASSERT_EQ(c.distortion.size(), 4u);
  EXPECT_NEAR(c.distortion[0], cam.distortion.k1, 0.005);
  EXPECT_NEAR(c.distortion[1], cam.distortion.k2, 0.01);
  EXPECT_NEAR(c.distortion[2], cam.distortion.p1, 5e-4);
  EXPECT_NEAR(c.distortion[3], cam.distortion.p2, 5e-4);
  for (double e : out.result.view_rms_px) EXPECT_LE(e, 0.5);

  // The file reads back as written, and the store has the same numbers.
  const campaign::CameraCalibration back = campaign::read_calibration_file(opt.output_file);
  EXPECT_EQ(back.image_width_px, 640);
  EXPECT_EQ(back.image_height_px, 360);
  EXPECT_DOUBLE_EQ(back.fx_px, c.fx_px);
  EXPECT_DOUBLE_EQ(back.cy_px, c.cy_px);
  EXPECT_EQ(back.distortion, c.distortion);
  const store::Database db = store::Database::open_existing(store_path.string());
  const auto rec = store::latest_camera_calibration(db);
  ASSERT_TRUE(rec);
  EXPECT_DOUBLE_EQ(rec->fx_px, c.fx_px);
  EXPECT_EQ(rec->distortion, c.distortion);
  EXPECT_EQ(rec->n_views, static_cast<std::int64_t>(out.views.size()));
  const auto views = store::list_camera_views(db, rec->calibration_id);
  ASSERT_EQ(views.size(), out.views.size());
  EXPECT_EQ(views[0].corners_px.size(), 54u);
  EXPECT_DOUBLE_EQ(views[3].rms_px, out.result.view_rms_px[3]);
  fs::remove_all(dir);
}

TEST(Calibrate, NamesTheInputWhenTheBoardIsNotThere) {
  const fs::path dir = temp_dir("none");
  const synth::PinholeCamera cam = webcam_640x360();
  synth::BoardSpec board;
  board.views = 3;
  synth::render_board_video(cam, board, (dir / "board.mp4").string());
  CalibrateOptions opt;
  opt.input = (dir / "board.mp4").string();
  opt.board.inner_cols = 7;  // not the board filmed
  opt.board.inner_rows = 5;
  try {
    run_calibrate(opt);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(opt.input), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("found whole in only 0 of 3"), std::string::npos)
        << e.what();
  }
  opt.input = (dir / "missing.mp4").string();
  EXPECT_THROW(run_calibrate(opt), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob::calibrate
