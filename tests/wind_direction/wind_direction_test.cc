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

#include <nlohmann/json.hpp>

#include "datasets/calibration_board.h"
#include "datasets/generate.h"
#include "pipeline/config/calibration_file.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/camera_pose.h"
#include "pipeline/store/database.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "tests/support/run_command.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180;

struct Tolerances {
  double tilt_deg, dir_deg, speed_rel;
  double theta_rms_deg, phi_rms_deg;  // kinematics against the truth's frames
  bool check_planar = true;           // the planar EKF's √cos ψ shortfall
};

const store::SummaryRecord* find(const std::vector<store::SummaryRecord>& v, const std::string& run,
                                 const std::string& method) {
  for (const auto& s : v)
    if (s.run_id == run && s.method == method) return &s;
  return nullptr;
}

// Per wind run: θ_xz and φ against the truth's frames, and the EKF 3-D's
// speed and direction error over the summary window.
struct RunErrors {
  std::string id;
  double theta_rms_deg = NAN, phi_rms_deg = NAN, speed_rel = NAN, dir_deg = NAN;
};

synth::CampaignSpec direction_spec(double scale, double run_s, double free_s) {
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
  return spec;
}

// Runs `windbob run MANIFEST` into dir/STORE_NAME.sqlite and checks it against
// the campaign's truth within `tol`; returns the wind runs' errors.
std::vector<RunErrors> run_and_check(const synth::GeneratedCampaign& generated,
                                     const std::string& manifest, const fs::path& dir,
                                     const std::string& store_name, const Tolerances& tol,
                                     const std::string& name) {
  std::vector<RunErrors> out;
  const fs::path store_path = dir / (store_name + ".sqlite");
  const fs::path log = dir / (store_name + ".log");
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + manifest + " --store " +
                          store_path.string() + " --jobs 2 --plain 2>" + log.string();
  const auto [status, table] = windbob::testing::run_capturing_stdout(cmd);
  EXPECT_EQ(status, 0) << read_text_file(log);
  if (status != 0) return out;
  std::printf("%s", table.c_str());
  EXPECT_NE(table.find("direction (ekf_3d)"), std::string::npos) << table;

  const auto db = store::Database::open_existing(store_path);
  const auto pose = store::get_camera_pose(db, "yaw20");
  EXPECT_TRUE(pose);
  if (!pose) return out;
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
    EXPECT_GT(n_theta, 100) << id;
    EXPECT_GT(n_phi, 100) << id;
    if (n_theta <= 100 || n_phi <= 100) continue;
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
    const bool complete = ekf3 && eq3 && ekf && ekf3->mean_m_s && ekf3->dir_mean_deg &&
                          eq3->mean_m_s && eq3->dir_mean_deg && ekf->mean_m_s;
    EXPECT_TRUE(complete) << id;
    if (!complete) continue;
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
    if (tol.check_planar && run.spec.wind_yaw_deg >= 20)
      EXPECT_NEAR(*ekf->mean_m_s / true_speed, std::sqrt(std::cos(run.spec.wind_yaw_deg * kDeg)),
                  0.03)
          << id;
    out.push_back(
        {id, theta_rms, phi_rms, *ekf3->mean_m_s / true_speed - 1, *ekf3->dir_mean_deg - true_dir});
  }
  return out;
}

void check_campaign(double scale, double run_s, double free_s, const Tolerances& tol,
                    const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_direction_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto generated =
      synth::generate_campaign(direction_spec(scale, run_s, free_s), dir.string());
  run_and_check(generated, generated.manifest, dir, "d", tol, name);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// The same campaign filmed through a webcam's lens (barrel k1 = -0.3, k2 = 0.1,
// decentring p1 = p2 = 1e-3), the camera calibrated as a user would: a
// chessboard filmed through the same lens, `windbob calibrate` on it, and its
// file given as camera.calibration_file (the manifest's true intrinsics
// removed). Run twice on the same videos: with the lens handled, checked
// within `tol`, and with only the calibration's focal length and principal
// point (the lens ignored), which must be measurably worse: θ_xz RMS at least
// twice the handled one on every wind run.
void check_through_lens(double scale, double run_s, double free_s, const Tolerances& tol,
                        const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("windbob_lens_direction_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec = direction_spec(scale, run_s, free_s);
  spec.lens_distortion = {.k1 = -0.3, .k2 = 0.1, .p1 = 1e-3, .p2 = 1e-3};
  const auto generated = synth::generate_campaign(spec, dir.string());

  synth::BoardSpec board;
  board.seed = spec.seed;
  board.supersample = scale > 0.5 ? 2 : 4;
  const fs::path board_video = dir / "board.mp4";
  synth::render_board_video(synth::campaign_camera(spec), board, board_video.string());
  const fs::path calibration = dir / "camera.yml";
  const auto [cal_status, cal_out] = windbob::testing::run_capturing_stdout(
      std::string(WINDBOB_BIN) + " calibrate " + board_video.string() + " --out " +
      calibration.string() + " 2>" + (dir / "calibrate.log").string());
  ASSERT_EQ(cal_status, 0) << read_text_file(dir / "calibrate.log");
  std::printf("%s", cal_out.c_str());
  const auto cal = campaign::read_calibration_file(calibration.string());
  ASSERT_TRUE(cal.rms_px);
  std::printf("%s: calibration RMS reprojection error %.3f px\n", name.c_str(), *cal.rms_px);
  EXPECT_LE(*cal.rms_px, 0.3);

  nlohmann::json manifest = nlohmann::json::parse(read_text_file(generated.manifest));
  manifest["camera"].erase("distortion");
  nlohmann::json handled = manifest, ignored = manifest;
  handled["camera"].erase("focal_px");
  handled["camera"].erase("principal_px");
  handled["camera"]["calibration_file"] = calibration.string();
  ignored["camera"]["focal_px"] = cal.square_focal_px();
  ignored["camera"]["principal_px"] = {cal.cx_px, cal.cy_px};
  const fs::path handled_path = dir / "handled.json", ignored_path = dir / "ignored.json";
  std::ofstream(handled_path) << handled.dump(2);
  std::ofstream(ignored_path) << ignored.dump(2);

  const auto with_lens = run_and_check(generated, handled_path.string(), dir, "handled", tol, name);
  // The lens ignored: no tolerance but the comparison (a loose one keeps the
  // checks inside run_and_check from failing the test).
  const Tolerances loose{90, 180, 1, 90, 180, false};
  const auto without = run_and_check(generated, ignored_path.string(), dir, "ignored", loose,
                                     name + " lens ignored");
  ASSERT_EQ(with_lens.size(), without.size());
  for (size_t i = 0; i < with_lens.size(); ++i) {
    const RunErrors &a = with_lens[i], &b = without[i];
    std::printf(
        "%s %s: lens handled / ignored: θ_xz RMS %.4f° / %.4f°, speed %+.2f %% / %+.2f %%, "
        "direction %+.2f° / %+.2f°\n",
        name.c_str(), a.id.c_str(), a.theta_rms_deg, b.theta_rms_deg, 100 * a.speed_rel,
        100 * b.speed_rel, a.dir_deg, b.dir_deg);
    EXPECT_GT(b.theta_rms_deg, 2 * a.theta_rms_deg) << a.id;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// CI: 640×360 (a third of 1080p), 16 s runs (12 s after the ramp), a 20 s free
// swing, square on and through the lens. Tolerances: tilt 0.3°, direction 4°,
// speed 3 %, θ_xz RMS 0.15°, φ RMS 3°.
constexpr Tolerances kSmall{0.3, 4.0, 0.03, 0.15, 3.0};
TEST(WindDirection, SmallCampaign) { check_campaign(1.0 / 3, 16, 20, kSmall, "small"); }
TEST(WindDirection, SmallCampaignThroughLens) {
  check_through_lens(1.0 / 3, 16, 20, kSmall, "small");
}

// Bench: 1080p, 30 s runs, a 45 s free swing; the target: direction within 3°,
// speed within 2 % (φ RMS 1°), θ_xz RMS 0.05° square on and 0.02° through the
// calibrated lens (calibration RMS within 0.3 px). The fitted tilt: within
// 0.1° square on, 0.2° through the lens (measured 0.12° off there, 6 of its
// σ; camera_pose.h says why that σ is a lower bound).
TEST(WindDirection, FullScale) {
  check_campaign(1.0, 30, 45, {0.1, 3.0, 0.02, 0.05, 1.0}, "1080p");
}
TEST(WindDirection, FullScaleThroughLens) {
  check_through_lens(1.0, 30, 45, {0.2, 3.0, 0.02, 0.02, 1.0}, "1080p");
}

}  // namespace
}  // namespace windbob
