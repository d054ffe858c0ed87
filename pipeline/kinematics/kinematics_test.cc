#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "pipeline/kinematics/camera_geometry.h"
#include "pipeline/kinematics/circle_fit.h"
#include "pipeline/kinematics/run_kinematics.h"
#include "pipeline/kinematics/still_start.h"
#include "pipeline/kinematics/synthetic_track_test_util.h"

namespace windbob::kinematics {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
using testing::synthetic_run;
using testing::SyntheticCamera;

double rms_deg(const std::vector<AngleSample>& got, const std::vector<double>& truth,
               size_t from = 0) {
  double ss = 0;
  int n = 0;
  for (size_t k = from; k < got.size(); ++k)
    if (std::isfinite(got[k].theta_rad)) ss += std::pow(got[k].theta_rad - truth[k], 2), ++n;
  return std::sqrt(ss / n) / kDeg;
}

TEST(CircleFit, FindsThePivotFromAFreeSwingArc) {
  SyntheticCamera cam;
  cam.roll_rad = 2 * kDeg;
  const auto run = synthetic_run("free", "free_swing", 0, 84 * kDeg, 6, 30, cam, 7);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& s : run.track.samples) pts.emplace_back(s.x_px, s.y_px);
  const CircleFit fit = fit_circle(pts);
  EXPECT_NEAR(fit.centre_px.x(), cam.pivot_x_px, 0.05);
  EXPECT_NEAR(fit.centre_px.y(), cam.pivot_y_px, 0.05);
  EXPECT_NEAR(fit.radius_px, 0.62 * cam.pixels_per_m, 0.05);
  EXPECT_NEAR(fit.rms_px, cam.noise_px * std::sqrt(1.0), 0.03);  // radial noise σ
  EXPECT_GT(fit.arc_deg, 150);                                   // ±84° decaying over 6 s
}

TEST(CircleFit, RefusesANarrowArc) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 50; ++i) {
    const double a = (i - 25) * 0.1 * kDeg;
    pts.emplace_back(960 + 700 * std::sin(a), 100 + 700 * std::cos(a));
  }
  EXPECT_THROW(fit_circle(pts), std::invalid_argument);
  EXPECT_THROW(fit_circle({{0, 0}, {1, 1}}), std::invalid_argument);
}

TEST(StillStart, DetectsTheStillSpanBeforeTheBlowerRamps) {
  SyntheticCamera cam;
  const auto run = synthetic_run("w", "wind", 4.0, 0, 5, 30, cam, 3, /*wind_start_s=*/2.5);
  const auto still = find_still_start(run.track.samples);
  ASSERT_TRUE(still);
  // The ball leaves the tolerance shortly after 2.5 s, minus the trimmed end.
  EXPECT_GT(still->duration_s, 2.0);
  EXPECT_LT(still->duration_s, 2.8);
  EXPECT_NEAR(still->x_px, cam.pivot_x_px, 0.05);
  EXPECT_NEAR(still->y_px, cam.pivot_y_px + 0.62 * cam.pixels_per_m, 0.05);
  EXPECT_NEAR(still->noise_px, cam.noise_px * std::sqrt(2.0), 0.04);
}

TEST(StillStart, NoneWhenTheRunStartsMoving) {
  SyntheticCamera cam;
  const auto run = synthetic_run("w", "wind", 4.0, 0, 5, 30, cam, 3, /*wind_start_s=*/0.0);
  EXPECT_FALSE(find_still_start(run.track.samples));
}

struct Campaign {
  SyntheticCamera cam;
  std::vector<testing::SyntheticRun> runs;
  std::vector<RunTrack> tracks() const {
    std::vector<RunTrack> t;
    for (const auto& r : runs) t.push_back(r.track);
    return t;
  }
};

Campaign make_campaign(double roll_deg, int downwind_sign, bool with_wind) {
  Campaign c;
  c.cam.roll_rad = roll_deg * kDeg;
  c.cam.downwind_sign = downwind_sign;
  // The free swing is held at 84° (a still start off the vertical), then released.
  c.runs.push_back(
      synthetic_run("free", "free_swing", 0, 84 * kDeg, 8, 30, c.cam, 11, 0, /*hold_s=*/1.0));
  if (with_wind) {
    c.runs.push_back(synthetic_run("w30", "wind", 2.5, 0, 8, 30, c.cam, 12));
    c.runs.push_back(synthetic_run("w60", "wind", 5.5, 0, 8, 30, c.cam, 13));
  }
  return c;
}

TEST(CameraGeometry, PivotVerticalAndDownwindFromTheRuns) {
  for (int sign : {1, -1}) {
    const Campaign c = make_campaign(1.5, sign, true);
    CameraSettings settings;
    const CameraGeometry g = camera_geometry(c.tracks(), settings);
    EXPECT_EQ(g.pivot_source, "fit");
    EXPECT_NEAR(g.pivot_px.x(), c.cam.pivot_x_px, 0.1);
    EXPECT_NEAR(g.pivot_px.y(), c.cam.pivot_y_px, 0.1);
    EXPECT_EQ(g.vertical_source, "wind_still_starts");
    // The vertical is the camera's rolled down direction.
    EXPECT_NEAR(std::atan2(-g.down().x(), g.down().y()), c.cam.roll_rad, 0.01 * kDeg);
    EXPECT_EQ(g.downwind_sign, sign);
    EXPECT_EQ(g.downwind_source, "wind_deflection");
  }
}

// A tracked blur streak sits slightly inside the arc, more the faster the ball
// moves (measured on windbob-synth 1080p: ~1–2 px at 60–120 px/frame). The
// pivot comes from the slowest third of the swing, so a bias growing linearly
// with speed moves it less than a third as far as a fit to every centre.
TEST(CameraGeometry, PivotFitIgnoresTheBlurBiasOfFastCentres) {
  Campaign c = make_campaign(0, 1, true);
  RunTrack& free = c.runs.front().track;
  const Eigen::Vector2d pivot(c.cam.pivot_x_px, c.cam.pivot_y_px);
  std::vector<Eigen::Vector2d> biased(free.samples.size());
  for (size_t k = 1; k + 1 < free.samples.size(); ++k) {
    const auto& a = free.samples[k - 1];
    const auto& b = free.samples[k + 1];
    const double speed_px = 0.5 * std::hypot(b.x_px - a.x_px, b.y_px - a.y_px);
    const Eigen::Vector2d p(free.samples[k].x_px, free.samples[k].y_px);
    biased[k] = p - (p - pivot).normalized() * 0.015 * speed_px;  // inward
  }
  for (size_t k = 1; k + 1 < free.samples.size(); ++k) {
    free.samples[k].x_px = biased[k].x();
    free.samples[k].y_px = biased[k].y();
  }
  std::vector<Eigen::Vector2d> all;
  for (const auto& s : free.samples) all.emplace_back(s.x_px, s.y_px);
  const double all_error_px = (fit_circle(all).centre_px - pivot).norm();
  EXPECT_GT(all_error_px, 0.8) << "the bias must matter here";
  const CameraGeometry g = camera_geometry(c.tracks(), CameraSettings{});
  EXPECT_LT((g.pivot_px - pivot).norm(), 0.3 * all_error_px);
}

TEST(CameraGeometry, ManifestValuesWin) {
  const Campaign c = make_campaign(0, 1, true);
  CameraSettings settings;
  settings.pivot_px = Eigen::Vector2d(c.cam.pivot_x_px + 0.5, c.cam.pivot_y_px);
  settings.downwind_sign = -1;
  const CameraGeometry g = camera_geometry(c.tracks(), settings);
  EXPECT_EQ(g.pivot_source, "manifest");
  EXPECT_DOUBLE_EQ(g.pivot_px.x(), c.cam.pivot_x_px + 0.5);
  EXPECT_EQ(g.downwind_sign, -1);
  EXPECT_EQ(g.downwind_source, "manifest");
}

TEST(CameraGeometry, ClearErrorWithoutFreeSwingOrPivot) {
  Campaign c = make_campaign(0, 1, true);
  c.runs.erase(c.runs.begin());
  try {
    camera_geometry(c.tracks(), {});
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("free swing"), std::string::npos) << e.what();
  }
}

// θ against the simulation's truth, with a rolled camera and wind towards −x:
// roll and mirror are removed, and the angle error is the detection noise's.
TEST(RunKinematics, ThetaMatchesTruth) {
  const Campaign c = make_campaign(1.5, -1, true);
  CameraSettings settings;
  const CameraGeometry g = camera_geometry(c.tracks(), settings);
  signal::DerivativeOptions filter;
  filter.method = signal::DerivativeMethod::zero_phase;
  for (const auto& run : c.runs) {
    const RunKinematics k = run_kinematics(run.track, g, settings, filter);
    ASSERT_EQ(k.samples.size(), run.theta_true_rad.size());
    EXPECT_EQ(k.reference.rest_source, run.track.kind == "wind" ? "still_start" : "campaign");
    EXPECT_NEAR(k.reference.pixels_per_m, c.cam.pixels_per_m, 0.2);
    // 0.1 px noise at 744 px is 0.008°; a bias in the vertical would add to it.
    EXPECT_LT(rms_deg(k.samples, run.theta_true_rad), 0.015) << run.track.run_id;
    // θ̇ against truth, away from the release and the ends.
    double ss = 0, ss_true = 0;
    for (size_t i = 10; i + 10 < k.samples.size(); ++i) {
      ss += std::pow(k.samples[i].theta_dot_rad_s - run.theta_dot_true_rad_s[i], 2);
      ss_true += std::pow(run.theta_dot_true_rad_s[i], 2);
    }
    EXPECT_LT(std::sqrt(ss / ss_true), 0.02) << run.track.run_id;  // 2 % of the signal
  }
}

TEST(RunKinematics, FreeSwingAloneUsesItsOscillationCentre) {
  const Campaign c = make_campaign(-1.0, 1, false);
  const CameraGeometry g = camera_geometry(c.tracks(), {});
  EXPECT_EQ(g.vertical_source, "free_swing_centre");
  EXPECT_EQ(g.downwind_source, "default");
  const RunKinematics k = run_kinematics(c.runs[0].track, g, {}, {});
  // Aitken's Δ² is exact for geometric decay; quadratic drag decays faster at
  // large amplitude, which leaves a bias of ~0.07° in this fallback vertical
  // (a campaign with wind runs takes the vertical from their still starts).
  EXPECT_LT(rms_deg(k.samples, c.runs[0].theta_true_rad), 0.1);
}

TEST(RunKinematics, FramesWithoutABallStayEmpty) {
  Campaign c = make_campaign(0, 1, true);
  auto& samples = c.runs[1].track.samples;
  for (int i = 100; i < 110; ++i) samples[i].seen = false;
  const CameraGeometry g = camera_geometry(c.tracks(), {});
  const RunKinematics k = run_kinematics(c.runs[1].track, g, {}, {});
  for (int i = 100; i < 110; ++i) {
    EXPECT_TRUE(std::isnan(k.samples[i].theta_rad));
    EXPECT_TRUE(std::isnan(k.samples[i].theta_dot_rad_s));
  }
  EXPECT_TRUE(std::isfinite(k.samples[99].theta_rad));
  EXPECT_TRUE(std::isfinite(k.samples[120].theta_dot_rad_s));
}

}  // namespace
}  // namespace windbob::kinematics
