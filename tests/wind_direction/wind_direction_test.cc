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
// swing. Tolerances: tilt 0.3°, direction 4°, speed 3 %.
TEST(WindDirection, SmallCampaign) { check_campaign(1.0 / 3, 16, 20, {0.3, 4.0, 0.03}, "small"); }

// Bench: 1080p, 30 s runs, a 45 s free swing; the target: direction within 3°,
// speed within 2 % (tilt within 0.1°).
TEST(WindDirection, FullScale) { check_campaign(1.0, 30, 45, {0.1, 3.0, 0.02}, "1080p"); }

}  // namespace
}  // namespace windbob
