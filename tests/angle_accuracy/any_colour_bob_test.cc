// A bob of any colour on a run that starts in motion, against windbob-synth's
// truth (640x360, 4 s runs): with no colour range in the manifest and no pink
// ball, the tracker finds the object that swings and learns its colour; a
// two-coloured bob is tracked by one fixed point of it; pink still takes its
// own path and a manifest range still wins; a video where nothing swings is a
// clear error.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/generate.h"
#include "pipeline/campaign/driver.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/store/detections.h"
#include "pipeline/video/test_files.h"
#include "tests/angle_accuracy/pixel_accuracy.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

// A 640x360 campaign of one run, in motion from its first frame unless still_start.
synth::CampaignSpec small_spec(synth::RunSpec run, bool still_start) {
  synth::CampaignSpec spec;
  spec.scale = 1.0 / 3;
  spec.duration_s = 4;
  spec.seed = 11;
  if (!still_start) spec.release_s = spec.still_s = 0;
  spec.runs = {std::move(run)};
  return spec;
}

synth::RunSpec free_swing(double theta0_deg) {
  synth::RunSpec r;
  r.id = "free";
  r.kind = campaign::RunKind::kFreeSwing;
  r.theta0_deg = theta0_deg;
  return r;
}

campaign::DriverResult decode_and_track(const std::string& manifest) {
  std::vector<campaign::StageEntry> stages;
  for (const auto& s : campaign::driver_stages())
    if (s.name == "decode" || s.name == "track") stages.push_back(s);
  campaign::DriverOptions o;
  o.jobs = 1;
  o.progress = campaign::ProgressStyle::kLog;
  return campaign::run_campaign(manifest, o, stages);
}

struct Tracked {
  testing::PixelAccuracy accuracy;
  std::vector<store::Detection> detections;
  nlohmann::json truth_run, camera, settings;  // settings: the stored tracker parameters
  std::string colour_source;
};

// Decodes and tracks the campaign's only run; its detections against the truth.
Tracked track(const synth::GeneratedCampaign& generated) {
  const auto result = decode_and_track(generated.manifest);
  for (const auto& out : result.outcomes)
    EXPECT_EQ(out.status, campaign::StageOutcome::Status::kOk) << out.stage << ": " << out.message;
  const auto truth = JsonReader::parse_file(generated.truth);
  Tracked t;
  t.truth_run = truth.at("runs").at(0);
  t.camera = truth.at("camera");
  const auto db = store::Database::open_existing(result.store_path);
  t.detections = store::get_detections(db, t.truth_run.at("id").get<std::string>());
  const auto settings = store::get_tracking_settings(db, t.truth_run.at("id").get<std::string>());
  if (settings) {
    t.settings = nlohmann::json::parse(settings->params_json);
    t.colour_source = settings->colour_source;
  }
  t.accuracy = testing::pixel_accuracy(t.detections, t.truth_run, t.camera);
  const auto& a = t.accuracy;
  std::printf(
      "%s: found %d of %d visible (%d occluded in truth), centre RMS %.3f px, tangential "
      "%+.3f, "
      "radial %+.3f px; colour %s\n",
      a.run_id.c_str(), a.found, a.visible, a.occluded, a.centre_rms_px, a.tangential_mean_px,
      a.radial_mean_px, t.settings.value("colour_method", "?").c_str());
  return t;
}

int count_status(const std::vector<store::Detection>& dets, const std::string& status) {
  int n = 0;
  for (const auto& d : dets) n += d.status == status;
  return n;
}

TEST(AnyColourBob, RedBobWithNoRangeAndNoStillStartIsFoundByItsSwing) {
  const video::testing::ScratchDir scratch;
  auto spec = small_spec(free_swing(30), false);
  spec.look.ball_colour = "red";
  spec.look.plain_wall = true;
  const auto generated = synth::generate_campaign(spec, scratch / "c");
  const Tracked t = track(generated);
  EXPECT_EQ(t.settings.value("colour_method", ""), "motion");
  EXPECT_EQ(t.settings.value("still_start", true), false);
  const auto& a = t.accuracy;
  // (Measured: 120 of 120 frames, 0.36 px.)
  EXPECT_GE(a.found, 0.99 * a.visible);
  EXPECT_LT(a.centre_rms_px, 0.5);
  // A visible ball on a plain wall is never called occluded.
  EXPECT_EQ(count_status(t.detections, "occluded"), 0);
  EXPECT_EQ(a.found_on_occluded, 0);
}

// Only the half away from the pivot is coloured: the tracked point is that
// half's centroid, a fixed point of the bob — offset from the centre towards
// the ball's bottom by a constant, so its spread about its own mean is small
// and the angle about the pivot is unbiased.
TEST(AnyColourBob, TwoColouredBobIsTrackedByOneFixedPoint) {
  const video::testing::ScratchDir scratch;
  auto spec = small_spec(free_swing(30), false);
  spec.look.ball_colour = "blue";
  spec.look.two_tone_ball = true;
  spec.look.plain_wall = true;
  const auto generated = synth::generate_campaign(spec, scratch / "c");
  const Tracked t = track(generated);
  EXPECT_EQ(t.settings.value("colour_method", ""), "motion, coloured part's centroid");
  const auto& a = t.accuracy;
  EXPECT_GE(a.found, 0.97 * a.visible);
  // Offsets along (radial, away from the pivot) and across (tangential) the string.
  const auto& cam = t.camera;
  const double px = cam.at("pivot_px").at(0).get<double>(),
               py = cam.at("pivot_px").at(1).get<double>();
  std::vector<double> radial, tangential;
  const auto& cx = t.truth_run.at("frames").at("cx_px");
  const auto& cy = t.truth_run.at("frames").at("cy_px");
  for (const auto& d : t.detections) {
    if (d.status != "ok") continue;
    const double tx = cx.at(d.frame).get<double>(), ty = cy.at(d.frame).get<double>();
    const double ux = tx - px, uy = ty - py, n = std::hypot(ux, uy);
    const double ex = *d.cx_px - tx, ey = *d.cy_px - ty;
    radial.push_back((ex * ux + ey * uy) / n);
    tangential.push_back((-ex * uy + ey * ux) / n);
  }
  ASSERT_GT(radial.size(), 100u);
  const auto mean_std = [](const std::vector<double>& v) {
    double m = 0, s = 0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) s += (x - m) * (x - m);
    return std::pair{m, std::sqrt(s / v.size())};
  };
  const auto [r_mean, r_std] = mean_std(radial);
  const auto [t_mean, t_std] = mean_std(tangential);
  const double radius_px = t.truth_run.at("frames").at("radius_px").at(0).get<double>();
  std::printf(
      "two-coloured: radial offset %.3f ± %.3f px (4r/3π = %.3f), tangential %.3f ± %.3f px\n",
      r_mean, r_std, 4 * radius_px / (3 * CV_PI), t_mean, t_std);
  // A half disc's centroid is 4r/(3π) from the centre (less the blur, shading).
  // (Measured: 3.55 px against 3.55.)
  EXPECT_NEAR(r_mean, 4 * radius_px / (3 * CV_PI), 0.15 * 4 * radius_px / (3 * CV_PI));
  EXPECT_LT(r_std, 0.5);
  EXPECT_LT(std::abs(t_mean), 0.3);
  EXPECT_LT(t_std, 0.5);
}

// Pink with a still start: the colour comes from the round pink ball of the
// first frames (no motion search, no second pass over the video) and the
// scene from those still frames.
TEST(AnyColourBob, PinkBallWithAStillStartKeepsItsFastPath) {
  const video::testing::ScratchDir scratch;
  synth::RunSpec wind;
  wind.id = "t40";
  wind.throttle_pct = 40;
  wind.wind_m_s = 3.4;
  const auto generated = synth::generate_campaign(small_spec(wind, true), scratch / "c");
  const Tracked t = track(generated);
  EXPECT_EQ(t.settings.value("colour_method", ""), "pink");
  EXPECT_EQ(t.settings.value("still_start", false), true);
  // (Measured: 119 of 120 frames, 0.45 px.)
  EXPECT_GE(t.accuracy.found, 0.98 * t.accuracy.visible);
  EXPECT_LT(t.accuracy.centre_rms_px, 0.6);
}

// A range in the manifest is used as given, whatever the ball looks like.
TEST(AnyColourBob, AManifestRangeStillWins) {
  const video::testing::ScratchDir scratch;
  auto spec = small_spec(free_swing(30), false);
  spec.look.ball_colour = "red";
  spec.look.plain_wall = true;
  const auto generated = synth::generate_campaign(spec, scratch / "c");
  auto manifest = JsonReader::parse_file(generated.manifest);
  manifest["tracking"] = {{"hsv_low", {172, 90, 60}}, {"hsv_high", {8, 255, 255}}};
  std::ofstream(generated.manifest) << manifest.dump(2);
  const Tracked t = track(generated);
  EXPECT_EQ(t.colour_source, "manifest");
  EXPECT_EQ(t.settings.value("colour_method", ""), "manifest");
  EXPECT_GE(t.accuracy.found, 0.99 * t.accuracy.visible);
}

// Nothing swings and nothing is pink: the track fails, naming the video and
// the manifest keys that would give the range.
TEST(AnyColourBob, NoSwingingObjectIsAClearError) {
  const video::testing::ScratchDir scratch;
  synth::RunSpec still;
  still.id = "still";
  still.throttle_pct = 0;
  still.wind_m_s = 0;
  auto spec = small_spec(still, true);
  spec.duration_s = 2;
  spec.effects = {};  // no turbulence: the ball hangs still
  spec.look.ball_colour = "green";
  spec.look.plain_wall = true;
  const auto generated = synth::generate_campaign(spec, scratch / "c");
  const auto result = decode_and_track(generated.manifest);
  bool failed = false;
  for (const auto& out : result.outcomes) {
    if (out.stage != "track") continue;
    failed = out.status == campaign::StageOutcome::Status::kFailed;
    EXPECT_NE(out.message.find("still.mp4"), std::string::npos) << out.message;
    EXPECT_NE(out.message.find("no object swinging"), std::string::npos) << out.message;
    EXPECT_NE(out.message.find("tracking.hsv_low and tracking.hsv_high"), std::string::npos)
        << out.message;
  }
  EXPECT_TRUE(failed);
}

}  // namespace
}  // namespace windbob
