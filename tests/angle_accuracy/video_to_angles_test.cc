// End to end on a small synthetic campaign (windbob-synth at quarter scale, 4 s
// runs): decode → track → kinematics through the driver, θ against the
// generator's truth, pivot against the camera's. Quarter scale means 4× fewer
// pixels per radian than the 1080p targets (≤ 0.02° wind, ≤ 0.05° free swing),
// so the bounds here are the targets scaled by 4; windbob_accuracy_1080p
// (tests/accuracy) asserts the targets themselves at full scale.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/generate.h"
#include "pipeline/campaign/driver.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/store/runs.h"
#include "pipeline/video/test_files.h"
#include "pipeline/vision/track_stage.h"
#include "tests/angle_accuracy/angle_accuracy.h"
#include "tests/angle_accuracy/pixel_accuracy.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

// The default campaign's runs with these ids, in its order.
std::vector<synth::RunSpec> default_runs(const std::vector<std::string>& ids) {
  std::vector<synth::RunSpec> runs;
  for (const auto& r : synth::CampaignSpec::default_runs())
    if (std::find(ids.begin(), ids.end(), r.id) != ids.end()) runs.push_back(r);
  return runs;
}

// The named stages of `windbob run` (decode, track, kinematics, …) over a manifest.
campaign::DriverResult run_stages(const std::string& manifest,
                                  const std::vector<std::string>& names) {
  std::vector<campaign::StageEntry> stages;
  for (const auto& s : campaign::driver_stages())
    if (std::find(names.begin(), names.end(), s.name) != names.end()) stages.push_back(s);
  EXPECT_EQ(stages.size(), names.size());
  campaign::DriverOptions o;
  o.jobs = 2;
  o.progress = campaign::ProgressStyle::kLog;
  return campaign::run_campaign(manifest, o, stages);
}

TEST(VideoToAngles, QuarterScaleCampaignMatchesTruth) {
  const video::testing::ScratchDir scratch;  // removed however the test ends
  const fs::path dir = scratch / "campaign";
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 4;
  const auto generated = synth::generate_campaign(spec, dir.string());

  const auto result = run_stages(generated.manifest, {"decode", "track", "kinematics"});
  for (const auto& out : result.outcomes)
    EXPECT_NE(out.status, campaign::StageOutcome::Status::kFailed)
        << out.stage << " " << out.run_id << ": " << out.message;

  const auto db = store::Database::open_existing(result.store_path);
  for (const auto& a : testing::angle_accuracy(db, generated.truth)) {
    std::printf("%s: θ RMS %.4f° (max %.4f°) on %d of %d visible frames, pivot %.3f px off\n",
                a.run_id.c_str(), a.theta_rms_deg, a.theta_max_deg, a.frames_with_theta,
                a.frames_visible, a.pivot_error_px);
    EXPECT_LT(a.theta_rms_deg, a.kind == "wind" ? 4 * 0.02 : 4 * 0.05) << a.run_id;
    EXPECT_LT(a.pivot_error_px, 1.0) << a.run_id;  // 1 px at full scale is 0.25 px here; loose
    // Coverage: 99.5 % is the 1080p target. At 480x270 the wind blows the ball
    // onto the coral mug below it, and frames where they touch are declined
    // ('occluded': the subsampled chroma merges them; taking them anyway
    // biased the fitted winds by ~10 %, measured) — 92-100 % of wind-run frames
    // are left (video branch, f9147c0), the free swing 97.5 %.
    EXPECT_GE(a.frames_with_theta, (a.kind == "wind" ? 0.9 : 0.97) * a.frames_visible) << a.run_id;
    EXPECT_EQ(a.theta_on_occluded, 0) << a.run_id;
  }
}

// The 60 and 70 % runs hang the ball over the bookshelf (its dark frame, books,
// a brown back carrying 0.7 of the ball's chroma): clutter that planes fitted
// around the ball cannot follow, and what the background learnt from the
// still start is for. The tracker with it against the tracker without it on
// the same videos, both against the generator's true centres. Half scale (the
// weighted centre needs a ball of >= 12 px radius), 9 s runs: the ball swings
// over the clutter while the blower comes up. Measured (seed 3), t60 / t70:
// found 267 / 250 of 270 against 230 / 192, pixel-angle RMS 0.032 / 0.033 deg
// against 0.53 / 1.09 deg.
TEST(VideoToAngles, LearntBackgroundTracksOverTheBookshelf) {
  const video::testing::ScratchDir scratch;  // removed however the test ends
  const fs::path dir = scratch / "campaign";
  synth::CampaignSpec spec;
  spec.scale = 0.5;
  spec.duration_s = 9;
  spec.seed = 3;
  spec.runs = default_runs({"t60", "t70"});
  const auto generated = synth::generate_campaign(spec, dir.string());
  const auto result = run_stages(generated.manifest, {"decode"});
  ASSERT_TRUE(result.ok());
  const auto db = store::Database::open_existing(result.store_path);
  const auto truth = JsonReader::parse_file(generated.truth);
  const auto& cam = truth.at("camera");
  for (const auto& run : truth.at("runs")) {
    const std::string id = run.at("id");
    const std::string video = (dir / run.at("video").get<std::string>()).string();
    testing::PixelAccuracy acc[2];
    for (int learnt = 0; learnt < 2; ++learnt) {
      vision::TrackOptions opt;  // as windbob-track sets them from the manifest
      opt.params.pivot_px = vision::manifest_pivot_px(db);
      opt.params.length_in_ball_radii = vision::manifest_length_in_ball_radii(db);
      opt.params.static_background = learnt;
      const auto res = vision::track_video(video, store::get_frames(db, id), std::nullopt, opt);
      acc[learnt] = testing::pixel_accuracy(res.detections, run, cam);
      std::printf("%s, %s: found %d of %d, pixel angle RMS %.4f deg, centre RMS %.3f px\n",
                  id.c_str(), learnt ? "learnt background" : "planes only", acc[learnt].found,
                  acc[learnt].visible, acc[learnt].angle_rms_deg, acc[learnt].centre_rms_px);
    }
    EXPECT_GE(acc[1].found, acc[0].found) << id;
    EXPECT_GE(acc[1].found, 0.9 * acc[1].visible) << id;
    EXPECT_LT(acc[1].angle_rms_deg, 0.05) << id;  // 1080p target 0.02, x 2 for half scale, + swing
    EXPECT_LT(acc[1].angle_rms_deg, 0.75 * acc[0].angle_rms_deg) << id;
  }
}

// A hand passes in front of the ball (twice per run): frames where part of the
// ball is hidden get no centre. Beside the learnt scene the ring around a ball
// the hand half covers no longer matches it, which tells those frames apart
// even when the visible part still looks round enough (before: 1 of 24 hidden
// frames of the free swing and 1 of 43 of t60 got a centre, 8 and 13 px off).
// 1080p, 20 s.
TEST(VideoToAngles, HandInFrontOfTheBallGivesNoAngle) {
  const video::testing::ScratchDir scratch;  // removed however the test ends
  const fs::path dir = scratch / "campaign";
  synth::CampaignSpec spec;
  spec.duration_s = 20;
  spec.seed = 5;
  spec.runs = default_runs({"free", "t40", "t60"});
  ASSERT_EQ(spec.runs.size(), 3u);
  for (auto& r : spec.runs) r.occlusion = true;
  spec.runs[1].distractor = true;  // and a second pink ball, a pink note
  const auto generated = synth::generate_campaign(spec, dir.string());
  const auto result = run_stages(generated.manifest, {"decode", "track", "kinematics"});
  ASSERT_TRUE(result.ok());
  const auto db = store::Database::open_existing(result.store_path);
  for (const auto& a : testing::angle_accuracy(db, generated.truth)) {
    std::printf("%s: θ on %d of %d visible frames, on %d occluded; θ RMS %.4f°\n", a.run_id.c_str(),
                a.frames_with_theta, a.frames_visible, a.theta_on_occluded, a.theta_rms_deg);
    EXPECT_EQ(a.theta_on_occluded, 0) << a.run_id;
    EXPECT_GE(a.frames_with_theta, 0.95 * a.frames_visible) << a.run_id;
    EXPECT_LT(a.theta_rms_deg, a.kind == "wind" ? 0.02 : 0.05) << a.run_id;
  }
}

// The free swing starts held at 84 deg beside the wall chart, where the
// coverage centre cannot be calibrated (the ring around the ball is not
// smooth); it is then calibrated at the swing's turning points against the
// ball's luma outline. Without that the chroma-only centre kept the offset
// measured beside the chart, every centre shared it, and the pivot fitted to
// the arc moved by it, amplified (the slow points sit mostly at the bottom):
// 1.35 px on the 60 s 1080p default free swing, 0.34 px with it. Here (1080p,
// 45 s, pivot not in the manifest, fitted by windbob-kinematics) 1.56 px
// without, 0.30 px with (measured).
TEST(VideoToAngles, FreeSwingPivotFitWithoutAManifestPivot) {
  const video::testing::ScratchDir scratch;  // removed however the test ends
  const fs::path dir = scratch / "campaign";
  synth::CampaignSpec spec;
  spec.duration_s = 45;
  spec.runs = default_runs({"free", "t40"});
  ASSERT_EQ(spec.runs.size(), 2u);
  spec.runs[1].duration_s = 5;  // its still start gives the vertical
  const auto generated = synth::generate_campaign(spec, dir.string());
  auto manifest = JsonReader::parse_file(generated.manifest);
  ASSERT_TRUE(manifest["camera"].contains("pivot_px"));
  manifest["camera"].erase("pivot_px");
  std::ofstream(generated.manifest) << manifest.dump(2);

  const auto result = run_stages(generated.manifest, {"decode", "track", "kinematics"});
  ASSERT_TRUE(result.ok());
  const auto db = store::Database::open_existing(result.store_path);
  for (const auto& a : testing::angle_accuracy(db, generated.truth)) {
    std::printf("%s: pivot %.3f px off, θ RMS %.4f°\n", a.run_id.c_str(), a.pivot_error_px,
                a.theta_rms_deg);
    EXPECT_LT(a.pivot_error_px, 0.6) << a.run_id;  // target 1 px
  }
}

}  // namespace
}  // namespace windbob
