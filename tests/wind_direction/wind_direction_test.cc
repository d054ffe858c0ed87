// The wind's speed and direction from video, against windbob-synth's truth: a
// campaign whose wind runs blow at 4.35 m/s yawed 0°, 20° and 45° out of the
// camera's plane, filmed by a camera tilted 10° (it looks down on the swing),
// through `windbob run`. Checked: the camera pose fitted to the free swing
// against the camera's true tilt; per run the EKF 3-D's and the 3-D
// equilibrium's speed and direction over the summary window against the true
// wind over the run's last 10 s; the planar EKF's reading printed beside them
// (its bias on a yawed wind) and its shortfall checked against the in-plane
// share √cos ψ the physics predicts. Scale and tolerances per test below.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/generate.h"
#include "pipeline/store/camera_pose.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "tests/support/run_command.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct Tolerances {
  double tilt_deg, dir_deg, speed_rel;
  double theta_rms_deg, phi_rms_deg;  // kinematics against the truth's frames
};

const store::SummaryRecord* find(const std::vector<store::SummaryRecord>& v, const std::string& run,
                                 const std::string& method) {
  for (const auto& s : v)
    if (s.run_id == run && s.method == method) return &s;
  return nullptr;
}

void check_campaign(double scale, double run_s, double free_s, const Tolerances& tol,
                    const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_direction_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.name = "direction";
  spec.scale = scale;
  spec.seed = 5;
  spec.duration_s = run_s;
  spec.camera_tilt_deg = 10;
  synth::RunSpec free = synth::CampaignSpec::default_runs().front();
  free.duration_s = free_s;
  spec.runs = {free};
  for (double yaw : {0.0, 20.0, 45.0}) {
    synth::RunSpec r;
    r.id = "yaw" + std::to_string(static_cast<int>(yaw));
    r.throttle_pct = 50 + yaw / 10;  // distinct throttles: the table sorts by them
    r.wind_m_s = 4.35;
    r.wind_yaw_deg = yaw;
    spec.runs.push_back(r);
  }
  const auto generated = synth::generate_campaign(spec, dir.string());
  const fs::path store_path = dir / "d.sqlite";
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store_path.string() + " --jobs 2 --plain 2>" + (dir / "log").string();
  const auto [status, table] = windbob::testing::run_capturing_stdout(cmd);
  ASSERT_EQ(status, 0) << read_text(dir / "log");
  std::printf("%s", table.c_str());
  EXPECT_NE(table.find("direction (ekf_3d)"), std::string::npos) << table;

  const auto db = store::Database::open_existing(store_path);
  const auto pose = store::get_camera_pose(db, "yaw20");
  ASSERT_TRUE(pose);
  EXPECT_EQ(pose->source, "free_swing");
  std::printf("%s: fitted camera tilt %.3f ± %.3f° (true 10°), pan %.3f ± %.3f° (true 0°)\n",
              name.c_str(), pose->tilt_deg, pose->tilt_sigma_deg.value_or(NAN), pose->pan_deg,
              pose->pan_sigma_deg.value_or(NAN));
  EXPECT_NEAR(pose->tilt_deg, 10, tol.tilt_deg);
  EXPECT_NEAR(pose->pan_deg, 0, tol.tilt_deg);

  const auto summaries = store::list_summaries(db);
  for (const auto& run : generated.runs) {
    if (run.spec.kind != campaign::RunKind::kWind) continue;
    const std::string& id = run.spec.id;
    // θ_xz over every frame with an angle, φ where the ball is out of the
    // vertical by more than 10° (φ means little nearer it).
    const auto kin = store::get_kinematics(db, id);
    double sq_theta = 0, sq_phi = 0;
    int n_theta = 0, n_phi = 0;
    for (const auto& k : kin) {
      if (k.frame < 0 || k.frame >= static_cast<std::int64_t>(run.frames.size()) || !k.theta_rad)
        continue;
      const auto& f = run.frames[static_cast<size_t>(k.frame)];
      sq_theta += std::pow(*k.theta_rad - f.theta_xz_rad, 2);
      ++n_theta;
      if (k.phi_rad && f.theta_rad > 10 * kDeg) {
        sq_phi += std::pow(std::remainder(*k.phi_rad - f.phi_rad, 2 * 3.14159265358979323846), 2);
        ++n_phi;
      }
    }
    ASSERT_GT(n_theta, 100) << id;
    ASSERT_GT(n_phi, 100) << id;
    const double theta_rms = std::sqrt(sq_theta / n_theta) / kDeg;
    const double phi_rms = std::sqrt(sq_phi / n_phi) / kDeg;
    std::printf("%s %s: θ_xz RMS %.4f° on %d frames, φ RMS %.3f° on %d frames (θ > 10°)\n",
                name.c_str(), id.c_str(), theta_rms, n_theta, phi_rms, n_phi);
    EXPECT_LT(theta_rms, tol.theta_rms_deg) << id;
    EXPECT_LT(phi_rms, tol.phi_rms_deg) << id;
    const double true_speed = run.last_10s.speed_mean_m_s;
    const double true_dir = std::atan2(run.last_10s.mean_m_s.y(), run.last_10s.mean_m_s.x()) / kDeg;
    const auto* ekf3 = find(summaries, id, "ekf_3d");
    const auto* eq3 = find(summaries, id, "equilibrium_3d");
    const auto* ekf = find(summaries, id, "ekf");
    ASSERT_TRUE(ekf3 && eq3 && ekf && ekf3->mean_m_s && ekf3->dir_mean_deg && eq3->mean_m_s &&
                eq3->dir_mean_deg && ekf->mean_m_s)
        << id;
    std::printf(
        "%s %s (yaw %.0f°): true %.3f m/s at %.2f°; ekf_3d %.3f m/s (%+.2f %%) at %.2f° (%+.2f°); "
        "equilibrium_3d %.3f m/s (%+.2f %%) at %.2f° (%+.2f°); planar ekf %.3f m/s (%+.2f %%)\n",
        name.c_str(), id.c_str(), run.spec.wind_yaw_deg, true_speed, true_dir, *ekf3->mean_m_s,
        100 * (*ekf3->mean_m_s / true_speed - 1), *ekf3->dir_mean_deg,
        *ekf3->dir_mean_deg - true_dir, *eq3->mean_m_s, 100 * (*eq3->mean_m_s / true_speed - 1),
        *eq3->dir_mean_deg, *eq3->dir_mean_deg - true_dir, *ekf->mean_m_s,
        100 * (*ekf->mean_m_s / true_speed - 1));
    EXPECT_NEAR(*ekf3->mean_m_s, true_speed, tol.speed_rel * true_speed) << id;
    EXPECT_NEAR(*ekf3->dir_mean_deg, true_dir, tol.dir_deg) << id;
    EXPECT_NEAR(*eq3->mean_m_s, true_speed, tol.speed_rel * true_speed) << id;
    EXPECT_NEAR(*eq3->dir_mean_deg, true_dir, tol.dir_deg) << id;
    // The planar EKF sees the in-plane share: tan θ_xz = tan θ cos ψ, and
    // tan θ ∝ W², so it reads √cos ψ of the speed (to first order).
    if (run.spec.wind_yaw_deg >= 20)
      EXPECT_NEAR(*ekf->mean_m_s / true_speed, std::sqrt(std::cos(run.spec.wind_yaw_deg * kDeg)),
                  0.03)
          << id;
  }
  fs::remove_all(dir);
}

// CI: 640×360 (a third of 1080p), 16 s runs (12 s after the ramp), a 20 s free
// swing. Tolerances: tilt 0.3°, direction 4°, speed 3 %, θ_xz RMS 0.15°, φ RMS 3°.
TEST(WindDirection, SmallCampaign) {
  check_campaign(1.0 / 3, 16, 20, {0.3, 4.0, 0.03, 0.15, 3.0}, "small");
}

// Bench: 1080p, 30 s runs, a 45 s free swing; the target: direction within 3°,
// speed within 2 % (tilt within 0.1°, θ_xz RMS 0.05°, φ RMS 1°).
TEST(WindDirection, FullScale) {
  check_campaign(1.0, 30, 45, {0.1, 3.0, 0.02, 0.05, 1.0}, "1080p");
}

}  // namespace
}  // namespace windbob
