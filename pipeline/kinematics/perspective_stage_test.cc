// windbob-kinematics with camera intrinsics on a short synthetic campaign whose
// ball leaves the camera's plane: windbob-synth's physics (quarter scale, wind
// azimuth out_of_plane = 10°, 3 % turbulence, a 1° camera roll) and its manifest,
// detections at the projected ball centres plus seeded noise (the tracker is not
// under test here). θ against truth θ_xz and φ against truth phi_rad; the same
// store without intrinsics falls back to the image angle about the pivot, which
// perspective biases by far more, and says so in its log.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>

#include "datasets/generate.h"
#include "pipeline/config/manifest.h"
#include "pipeline/kinematics/kinematics_stage.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::kinematics {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

struct Errors {
  double theta_rms_deg = 0;
  double phi_mean_deg = 0, phi_rms_deg = 0;  // over frames deflected > 5°
  int n_theta = 0, n_phi = 0;
};

Errors errors(const store::Database& db, const synth::RunTruth& truth) {
  std::map<std::int64_t, store::KinematicsRow> rows;
  for (const auto& r : store::get_kinematics(db, truth.spec.id)) rows[r.frame] = r;
  Errors e;
  double s2 = 0, p1 = 0, p2 = 0;
  for (size_t k = 0; k < truth.frames.size(); ++k) {
    const auto& f = truth.frames[k];
    const auto it = rows.find(static_cast<std::int64_t>(k));
    if (it == rows.end() || !it->second.theta_rad) continue;
    s2 += std::pow(*it->second.theta_rad - f.theta_xz_rad, 2), ++e.n_theta;
    if (f.theta_rad > 5 * kDeg && it->second.phi_rad) {
      const double d = std::remainder(*it->second.phi_rad - f.phi_rad, 2 * std::numbers::pi);
      p1 += d, p2 += d * d, ++e.n_phi;
    }
  }
  e.theta_rms_deg = std::sqrt(s2 / std::max(1, e.n_theta)) / kDeg;
  if (e.n_phi > 0) {
    e.phi_mean_deg = p1 / e.n_phi / kDeg;
    e.phi_rms_deg = std::sqrt(p2 / e.n_phi) / kDeg;
  }
  return e;
}

TEST(PerspectiveStage, OutOfPlaneBallGivesThetaXzAndPhi) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 8;  // 3 s still, 1 s ramp, 4 s of wind
  spec.camera_roll_deg = 1.0;
  spec.effects = {{"turbulence", 0.03}, {"out_of_plane", 10.0}};
  std::vector<synth::RunSpec> runs;
  for (const auto& r : synth::CampaignSpec::default_runs())
    if (r.id == "t40" || r.id == "t70") runs.push_back(r);
  ASSERT_EQ(runs.size(), 2u);
  spec.runs = runs;
  std::vector<synth::RunTruth> truths;
  for (size_t i = 0; i < runs.size(); ++i) truths.push_back(synth::simulate_run(spec, i));
  const campaign::Manifest manifest = synth::campaign_manifest(spec, truths, dir.string());
  ASSERT_TRUE(manifest.camera.focal_px.has_value());
  EXPECT_DOUBLE_EQ(*manifest.camera.focal_px, 416.0);  // 1664 px at 1080p, a quarter here

  const auto db = store::Database::open((dir / "s.sqlite").string());
  store::put_campaign(db, {manifest.campaign, (dir / "manifest.json").string(),
                           campaign::manifest_to_json(manifest, dir.string()).dump(), ""});
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.1);  // px; ≈ the tracker's at quarter scale
  for (const auto& t : truths) {
    store::put_run(db,
                   {t.spec.id, "wind", t.spec.throttle_pct, (dir / (t.spec.id + ".mp4")).string(),
                    std::nullopt, std::nullopt, std::nullopt, std::nullopt});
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

  std::map<std::string, Errors> with;
  for (const auto& t : truths) {
    const auto out = run_kinematics_stage(db, t.spec.id);
    EXPECT_NE(out.message.find(
                  "perspective: f 416.0 px, principal (240.0, 135.0) px from manifest"),
              std::string::npos)
        << out.message;
    const Errors e = with[t.spec.id] = errors(db, t);
    std::printf(
        "%s with intrinsics: θ RMS %.4f° on %d frames; φ error mean %+.3f° rms %.3f° on %d\n",
        t.spec.id.c_str(), e.theta_rms_deg, e.n_theta, e.phi_mean_deg, e.phi_rms_deg, e.n_phi);
    EXPECT_EQ(e.n_theta, static_cast<int>(t.frames.size()));
    // 0.1 px at 0.6 m × 325 px/m is 0.03°; depth noise adds about half of it.
    EXPECT_LT(e.theta_rms_deg, 0.05) << t.spec.id;
  }
  // φ ≈ 10° from the depth: t70 hangs ≈ 33° out, ≈ 6 cm behind the plane, t40
  // ≈ 9° out, ≈ 1.6 cm (φ's noise is the depth noise, ≈ 1 mm, over L sinθ).
  EXPECT_GT(with["t70"].n_phi, 100);
  EXPECT_LT(std::abs(with["t70"].phi_mean_deg), 0.2);
  EXPECT_LT(with["t70"].phi_rms_deg, 0.5);
  EXPECT_GT(with["t40"].n_phi, 100);
  EXPECT_LT(std::abs(with["t40"].phi_mean_deg), 0.5);
  EXPECT_LT(with["t40"].phi_rms_deg, 1.5);

  // The same detections without intrinsics: the image angle about the pivot.
  auto campaign_row = *store::get_campaign(db);
  auto doc = nlohmann::json::parse(campaign_row.manifest_json);
  doc["camera"].erase("focal_px");
  doc["camera"].erase("principal_px");
  campaign_row.manifest_json = doc.dump();
  store::put_campaign(db, campaign_row);
  for (const auto& t : truths) {
    const auto out = run_kinematics_stage(db, t.spec.id);
    EXPECT_FALSE(out.skipped);  // the intrinsics are inputs of the stage
    EXPECT_NE(out.message.find("no camera intrinsics"), std::string::npos) << out.message;
    const Errors e = errors(db, t);
    std::printf("%s without: θ RMS %.4f°\n", t.spec.id.c_str(), e.theta_rms_deg);
    EXPECT_EQ(e.n_phi, 0) << t.spec.id;  // φ not measured
    // Perspective: ≈ 0.05° at t40, ≈ 0.6° at t70 (y ∝ sinθ, its bias ∝ y sinθ).
    EXPECT_GT(e.theta_rms_deg, (t.spec.id == "t70" ? 10 : 1.5) * with[t.spec.id].theta_rms_deg)
        << t.spec.id;
  }

  // A focal length alone: the principal point is the decoded image's centre
  // ((W − 1)/2, (H − 1)/2, half a pixel from the generator's W/2: harmless).
  doc["camera"]["focal_px"] = *manifest.camera.focal_px;
  campaign_row.manifest_json = doc.dump();
  store::put_campaign(db, campaign_row);
  const auto& t70 = truths.back();
  EXPECT_THROW(run_kinematics_stage(db, t70.spec.id), std::runtime_error);  // not decoded yet
  store::VideoInfo video;
  video.width = spec.width_px();
  video.height = spec.height_px();
  store::set_video_info(db, t70.spec.id, video);
  const auto out = run_kinematics_stage(db, t70.spec.id);
  EXPECT_NE(out.message.find("principal (239.5, 134.5) px from image_centre"), std::string::npos)
      << out.message;
  EXPECT_LT(errors(db, t70).theta_rms_deg, 1.1 * with[t70.spec.id].theta_rms_deg);
}

}  // namespace
}  // namespace windbob::kinematics
