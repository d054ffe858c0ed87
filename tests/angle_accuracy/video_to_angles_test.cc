// End to end on a small synthetic campaign (windbob-synth at quarter scale, 4 s
// runs): decode → track → kinematics through the driver, θ against the
// generator's truth, pivot against the camera's. Quarter scale means 4× fewer
// pixels per radian than the 1080p targets (≤ 0.02° wind, ≤ 0.05° free swing),
// so the bounds here are the targets scaled by 4; scripts/bench.sh measures
// full scale.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "datasets/generate.h"
#include "pipeline/campaign/driver.h"
#include "tests/angle_accuracy/angle_accuracy.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

TEST(VideoToAngles, QuarterScaleCampaignMatchesTruth) {
  const fs::path dir = fs::temp_directory_path() / ("windbob_v2a_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 4;
  const auto generated = synth::generate_campaign(spec, dir.string());

  std::vector<campaign::StageEntry> stages;
  for (const auto& s : campaign::driver_stages())
    if (s.name == "decode" || s.name == "track" || s.name == "kinematics") stages.push_back(s);
  ASSERT_EQ(stages.size(), 3u);
  campaign::DriverOptions o;
  o.jobs = 2;
  o.progress = campaign::ProgressStyle::kLog;
  const auto result = campaign::run_campaign(generated.manifest, o, stages);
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
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
