// A pendulum as people film it: 1.7 m long, swinging ±10°, the pivot 200 px
// above a 960×540 frame (windbob-synth --profile long_pendulum at half scale).
// The arc alone cannot place the pivot; with the ball's apparent size giving the
// arc's radius, kinematics must, and θ and its period must follow the truth.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "datasets/generate.h"
#include "datasets/profiles.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/kinematics.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

// Mean period from the upward zero crossings of θ − mean (linear interpolation).
double period_s(const std::vector<double>& t, const std::vector<double>& theta) {
  double mean = 0;
  for (double v : theta) mean += v;
  mean /= theta.size();
  std::vector<double> up;
  for (size_t k = 1; k < theta.size(); ++k) {
    const double a = theta[k - 1] - mean, b = theta[k] - mean;
    if (a < 0 && b >= 0) up.push_back(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b));
  }
  if (up.size() < 2) return NAN;
  return (up.back() - up.front()) / (up.size() - 1);
}

TEST(LongPendulum, PivotAboveTheFrameFromTheArcAndTheBallsSize) {
  const fs::path dir = fs::temp_directory_path() / ("windbob_long_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.name = "long";
  spec.seed = 3;
  spec.scale = 0.5;
  spec.still_s = 2;
  spec.write_pivot_px = false;
  spec.runs.resize(2);  // the free swing and the 20 % run
  spec.runs[0].duration_s = 20;
  spec.runs[1].duration_s = 8;
  synth::apply_profile(spec, "long_pendulum");
  const auto generated = synth::generate_campaign(spec, dir.string());
  const Eigen::Vector2d pivot_true = synth::campaign_camera(spec).project(Eigen::Vector3d::Zero());
  ASSERT_LT(pivot_true.y(), -100) << "the profile must put the pivot above the frame";

  const fs::path store_path = dir / "long.sqlite";
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store_path.string() + " --until kinematics --plain 2>" +
                          (dir / "log").string();
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << read_text_file(dir / "log");

  const auto db = store::Database::open_existing(store_path);
  const auto ref = store::get_reference(db, "free");
  ASSERT_TRUE(ref.has_value());
  ASSERT_EQ(ref->pivot_source, "fit");
  ASSERT_TRUE(ref->pivot_sigma_x_px && ref->pivot_sigma_y_px && ref->theta_scale_sigma);
  const double dx = ref->pivot_x_px - pivot_true.x(), dy = ref->pivot_y_px - pivot_true.y();
  std::printf(
      "pivot (%.2f, %.2f) px, true (%.2f, %.2f): error (%+.2f, %+.2f) px, σ (%.2f, %.2f) px\n",
      ref->pivot_x_px, ref->pivot_y_px, pivot_true.x(), pivot_true.y(), dx, dy,
      *ref->pivot_sigma_x_px, *ref->pivot_sigma_y_px);
  // Across the swing the arc places the pivot; along the string the ball's
  // apparent radius does, and the tracker's radius (a thresholded disc of
  // about 10 px) is 2–3 % large: measured (+0.1, −14.3) px with σ (0.4, 15.5).
  EXPECT_LT(std::abs(dx), 1.0);
  EXPECT_LT(std::abs(dy), 25.0);
  EXPECT_LT(std::abs(dx), 3 * *ref->pivot_sigma_x_px + 0.5);
  EXPECT_LT(std::abs(dy), 3 * *ref->pivot_sigma_y_px);

  // θ of the free swing after its release against the generator's.
  const auto rows = store::get_kinematics(db, "free");
  const auto& truth = generated.runs[0];
  ASSERT_EQ(rows.size(), truth.frames.size());
  std::vector<double> t, theta, theta_true;
  double ss = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (truth.frames[k].t_s < truth.release_s + 0.5 || !rows[k].theta_rad) continue;
    t.push_back(truth.frames[k].t_s);
    theta.push_back(*rows[k].theta_rad);
    theta_true.push_back(truth.frames[k].theta_xz_rad);
    ss += std::pow(theta.back() - theta_true.back(), 2);
  }
  ASSERT_GT(t.size(), 400u);
  const double rms_deg = std::sqrt(ss / t.size()) * 180 / M_PI;
  const double p = period_s(t, theta), p_true = period_s(t, theta_true);
  std::printf("θ RMS error %.4f°; period %.5f s, true %.5f s (%+.4f %%)\n", rms_deg, p, p_true,
              100 * (p / p_true - 1));
  EXPECT_NEAR(p, p_true, 0.001 * p_true);
  // A pivot 14 px too high on a 550 px arm scales θ by 2.5 %: 0.15° RMS on a ±10°
  // swing; held to 0.4°. The stored relative σ of θ says as much.
  EXPECT_LT(rms_deg, 0.4);
  EXPECT_GT(*ref->theta_scale_sigma, 0.005);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
