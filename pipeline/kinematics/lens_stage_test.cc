// windbob-kinematics through a distorting lens: a 640×360 synthetic campaign
// filmed with a cheap webcam's lens (k1 = −0.3, k2 = 0.1, p1 = p2 = 1e-3), its
// camera calibrated by windbob-calibrate from the chessboard video rendered
// through the same lens, and detections at the truth's distorted centres plus
// seeded noise (the tracker is not under test here). θ against truth θ_xz with
// the calibration file (centres undistorted) and with the same calibration's
// focal length and principal point but no distortion: the lens left in must
// cost measurably more.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>

#include "datasets/calibration_board.h"
#include "datasets/generate.h"
#include "pipeline/calibrate/run_calibrate.h"
#include "pipeline/config/manifest.h"
#include "pipeline/kinematics/kinematics_stage.h"
#include "pipeline/kinematics/lens_undistortion.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::kinematics {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

double theta_rms_deg(const store::Database& db, const synth::RunTruth& truth, int* n) {
  std::map<std::int64_t, store::KinematicsRow> rows;
  for (const auto& r : store::get_kinematics(db, truth.spec.id)) rows[r.frame] = r;
  double s2 = 0;
  *n = 0;
  for (size_t k = 0; k < truth.frames.size(); ++k) {
    const auto it = rows.find(static_cast<std::int64_t>(k));
    if (it == rows.end() || !it->second.theta_rad) continue;
    s2 += std::pow(*it->second.theta_rad - truth.frames[k].theta_xz_rad, 2), ++*n;
  }
  return std::sqrt(s2 / std::max(1, *n)) / kDeg;
}

// cv::undistortPoints (iterated to 1e-12) inverts the generator's own
// forward lens model over the whole 640×360 frame, corners included.
TEST(LensStage, UndistortionInvertsTheSyntheticLensEverywhereInTheFrame) {
  synth::CampaignSpec spec;
  spec.scale = 1.0 / 3.0;
  spec.lens_distortion.k1 = -0.3;
  spec.lens_distortion.k2 = 0.1;
  spec.lens_distortion.p1 = 1e-3;
  spec.lens_distortion.p2 = 1e-3;
  const synth::PinholeCamera cam = synth::campaign_camera(spec);
  campaign::CameraCalibration c;
  c.fx_px = c.fy_px = cam.focal_px;
  c.cx_px = cam.principal_px.x();
  c.cy_px = cam.principal_px.y();
  c.distortion = {-0.3, 0.1, 1e-3, 1e-3};
  const LensUndistortion lens(c);
  double worst_px = 0, largest_shift_px = 0;
  for (double u = 0; u <= 639; u += 639.0 / 16)
    for (double v = 0; v <= 359; v += 359.0 / 9) {
      const Eigen::Vector2d ideal(u, v);
      const Eigen::Vector2d seen =
          cam.principal_px +
          cam.focal_px * cam.distortion.distort((ideal - cam.principal_px) / cam.focal_px);
      worst_px = std::max(worst_px, (lens.undistort(seen) - ideal).norm());
      largest_shift_px = std::max(largest_shift_px, (seen - ideal).norm());
    }
  EXPECT_LE(worst_px, 1e-6);
  EXPECT_GT(largest_shift_px, 20);  // the lens moves the frame's corners by tens of pixels
}

TEST(LensStage, UndistortedCentresMeetTheTruthAndTheLensLeftInDoesNot) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  synth::CampaignSpec spec;
  spec.scale = 1.0 / 3.0;  // 640×360
  spec.duration_s = 8;     // wind runs: 3 s still, 1 s ramp, 4 s of wind
  spec.lens_distortion.k1 = -0.3;
  spec.lens_distortion.k2 = 0.1;
  spec.lens_distortion.p1 = 1e-3;
  spec.lens_distortion.p2 = 1e-3;
  std::vector<synth::RunSpec> runs;
  for (const auto& r : synth::CampaignSpec::default_runs())
    if (r.id == "free" || r.id == "t40" || r.id == "t70") runs.push_back(r);
  ASSERT_EQ(runs.size(), 3u);
  spec.runs = runs;

  // The camera calibrated from its own board video.
  synth::BoardSpec board;
  board.seed = 11;
  board.supersample = 3;
  synth::EncoderOptions encoder;
  encoder.crf = 15;
  synth::render_board_video(synth::campaign_camera(spec), board, (dir / "board.mp4").string(),
                            encoder);
  calibrate::CalibrateOptions cal;
  cal.input = (dir / "board.mp4").string();
  cal.output_file = (dir / "camera.yml").string();
  const auto calibration = calibrate::run_calibrate(cal).result.camera;

  std::vector<synth::RunTruth> truths;
  for (size_t i = 0; i < runs.size(); ++i) truths.push_back(synth::simulate_run(spec, i));
  campaign::Manifest manifest = synth::campaign_manifest(spec, truths, dir.string());
  manifest.camera.focal_px.reset();
  manifest.camera.principal_px.reset();
  ASSERT_TRUE(manifest.camera.distortion);  // the generator writes the true lens: not used here
  manifest.camera.distortion.reset();
  manifest.camera.calibration_file = cal.output_file;

  const auto db = store::Database::open((dir / "s.sqlite").string());
  const auto put_manifest = [&](const nlohmann::json& doc) {
    store::put_campaign(db, {manifest.campaign, (dir / "manifest.json").string(), doc.dump(), ""});
  };
  nlohmann::json doc = campaign::manifest_to_json(manifest, dir.string());
  put_manifest(doc);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.1);  // px
  for (const auto& t : truths) {
    const bool free = t.spec.kind == campaign::RunKind::kFreeSwing;
    store::put_run(db, {t.spec.id, free ? "free_swing" : "wind",
                        free ? std::nullopt : std::optional<double>(t.spec.throttle_pct),
                        (dir / (t.spec.id + ".mp4")).string(), std::nullopt, std::nullopt,
                        std::nullopt, std::nullopt});
    store::VideoInfo video;
    video.width = spec.width_px();
    video.height = spec.height_px();
    store::set_video_info(db, t.spec.id, video);
    store::Transaction tx(db);
    auto ins = db.prepare(
        "INSERT INTO detection (run_id, frame, t_s, cx_px, cy_px, radius_px, score, status) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (size_t k = 0; k < t.frames.size(); ++k) {
      const auto& f = t.frames[k];
      ins.bind_all(t.spec.id, static_cast<std::int64_t>(k), f.t_s, f.centre_px.x() + noise(rng),
                   f.centre_px.y() + noise(rng), f.radius_px, 1.0, "ok");
      ins.run();
    }
    store::finish_stage_run(db, store::begin_stage_run(db, kTrackStage, t.spec.id, "h", "v"), "ok");
    tx.commit();
  }

  std::map<std::string, double> handled;
  for (const auto& t : truths) {
    const auto out = run_kinematics_stage(db, t.spec.id);
    EXPECT_NE(out.message.find("ball centres undistorted with the lens from calibration_file"),
              std::string::npos)
        << out.message;
    int n = 0;
    handled[t.spec.id] = theta_rms_deg(db, t, &n);
    EXPECT_EQ(n, static_cast<int>(t.frames.size()));
    std::printf("%s lens undistorted: θ RMS %.4f°\n", t.spec.id.c_str(), handled[t.spec.id]);
  }

  // The same detections and the same calibration's f and c, the lens ignored.
  doc["camera"].erase("calibration_file");
  doc["camera"]["focal_px"] = calibration.square_focal_px();
  doc["camera"]["principal_px"] = {calibration.cx_px, calibration.cy_px};
  put_manifest(doc);
  std::map<std::string, double> ignored;
  for (const auto& t : truths) {
    const auto out = run_kinematics_stage(db, t.spec.id);
    EXPECT_FALSE(out.skipped);  // the lens is an input of the stage
    EXPECT_EQ(out.message.find("undistorted"), std::string::npos) << out.message;
    int n = 0;
    ignored[t.spec.id] = theta_rms_deg(db, t, &n);
    std::printf("%s lens ignored:     θ RMS %.4f°\n", t.spec.id.c_str(), ignored[t.spec.id]);
  }
  // Measured: 0.022–0.026° undistorted (0.1 px of noise at 0.6 m × 433 px/m is
  // 0.02° per frame before the filter), 0.07° (t40), 0.18° (t70) and 0.12° (free
  // swing) with the lens left in.
  for (const auto& t : truths) {
    const std::string& id = t.spec.id;
    EXPECT_LT(handled[id], 0.04) << id;
    EXPECT_GT(ignored[id], 2.5 * handled[id]) << id;
    EXPECT_GT(ignored[id] - handled[id], 0.04) << id;
  }
}

}  // namespace
}  // namespace windbob::kinematics
