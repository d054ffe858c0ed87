// End to end at quarter scale with the ball out of the camera's plane: a short
// synthetic campaign (windbob-synth, wind azimuth out_of_plane = 10°, turbulence)
// through decode → track → kinematics, θ and φ against the generator's truth
// (θ_xz and the spherical φ of truth.json). With the true intrinsics the
// generator writes into the manifest, the ray–sphere solve must give θ_xz and φ;
// the same store without intrinsics must fall back to the image angle about the
// pivot, which perspective biases by far more, and say so in its log.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>

#include "datasets/generate.h"
#include "pipeline/campaign/driver.h"
#include "pipeline/kinematics/kinematics_stage.h"
#include "pipeline/store/kinematics.h"
#include "pipeline/store/runs.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180;

struct Errors {
  double theta_rms_deg = 0;
  double phi_mean_deg = 0, phi_rms_deg = 0;  // over frames deflected > 15°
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
    if (f.occluded || it == rows.end() || !it->second.theta_rad) continue;
    s2 += std::pow(*it->second.theta_rad - f.theta_xz_rad, 2), ++e.n_theta;
    if (f.theta_rad > 15 * kDeg && it->second.phi_rad) {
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

TEST(KinematicsVideo, OutOfPlaneBallGivesThetaXzAndPhiThroughPerspective) {
  const fs::path dir = fs::temp_directory_path() / ("windbob_kinvid_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 7;  // 3 s still, 1 s ramp, 3 s of wind
  spec.effects = {{"turbulence", 0.03}, {"out_of_plane", 10.0}};
  std::vector<synth::RunSpec> runs;
  for (const auto& r : synth::CampaignSpec::default_runs())
    if (r.id == "t40" || r.id == "t70") runs.push_back(r);
  ASSERT_EQ(runs.size(), 2u);
  spec.runs = runs;
  const auto generated = synth::generate_campaign(spec, dir.string());

  std::vector<campaign::StageEntry> stages;
  for (const auto& s : campaign::driver_stages())
    if (s.name == "decode" || s.name == "track" || s.name == "kinematics") stages.push_back(s);
  ASSERT_EQ(stages.size(), 3u);
  campaign::DriverOptions o;
  o.jobs = 2;
  o.progress = campaign::ProgressStyle::kLog;
  const auto result = campaign::run_campaign(generated.manifest, o, stages);
  for (const auto& out : result.outcomes) {
    EXPECT_NE(out.status, campaign::StageOutcome::Status::kFailed)
        << out.stage << " " << out.run_id << ": " << out.message;
    if (out.stage == "kinematics")
      EXPECT_NE(out.message.find("perspective: f 416.0 px"), std::string::npos) << out.message;
  }

  const auto db = store::Database::open_existing(result.store_path);
  std::map<std::string, Errors> with;
  for (const auto& t : generated.runs) {
    const Errors e = with[t.spec.id] = errors(db, t);
    std::printf("%s with intrinsics: θ RMS %.4f° on %d frames; φ error mean %+.3f° rms %.3f° on %d\n",
                t.spec.id.c_str(), e.theta_rms_deg, e.n_theta, e.phi_mean_deg, e.phi_rms_deg,
                e.n_phi);
    EXPECT_GT(e.n_theta, 0.95 * t.frames.size()) << t.spec.id;
    // Quarter scale: 4× the 1080p target of 0.02°.
    EXPECT_LT(e.theta_rms_deg, 0.08) << t.spec.id;
  }
  // t70 hangs ≈ 30° out at φ ≈ 10°, ≈ 6 cm behind the plane: φ from the depth.
  ASSERT_GT(with["t70"].n_phi, 50);
  EXPECT_LT(std::abs(with["t70"].phi_mean_deg), 0.5);
  EXPECT_LT(with["t70"].phi_rms_deg, 1.5);

  // The same tracks without intrinsics: the image angle about the pivot.
  auto campaign_row = *store::get_campaign(db);
  auto doc = nlohmann::json::parse(campaign_row.manifest_json);
  doc["camera"].erase("focal_px");
  doc["camera"].erase("principal_px");
  campaign_row.manifest_json = doc.dump();
  store::put_campaign(db, campaign_row);
  for (const auto& t : generated.runs) {
    const auto out = kinematics::run_kinematics_stage(db, t.spec.id);
    EXPECT_FALSE(out.skipped);  // the intrinsics are inputs
    EXPECT_NE(out.message.find("no camera intrinsics"), std::string::npos) << out.message;
    const Errors e = errors(db, t);
    std::printf("%s without: θ RMS %.4f°\n", t.spec.id.c_str(), e.theta_rms_deg);
    EXPECT_EQ(e.n_phi, 0) << t.spec.id;  // φ not measured
    if (t.spec.id == "t70") EXPECT_GT(e.theta_rms_deg, 3 * with[t.spec.id].theta_rms_deg);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
