// The pivot and the arc's radius fitted together (pivot_fit.h), and a camera
// moved between runs (camera_shift.h), against tracks of known truth.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/kinematics/camera_geometry.h"
#include "pipeline/kinematics/camera_shift.h"
#include "pipeline/kinematics/pivot_fit.h"
#include "pipeline/kinematics/run_kinematics.h"
#include "pipeline/kinematics/synthetic_track_test_util.h"

namespace windbob::kinematics {
namespace {

constexpr double kDeg = M_PI / 180;

// Points on an arc of ±half_deg about the bottom of a circle, with seeded noise.
std::vector<Eigen::Vector2d> arc(const Eigen::Vector2d& centre, double radius, double half_deg,
                                 int n, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, noise_px);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = half_deg * kDeg * std::sin(0.37 * i);  // a swing's uneven coverage
    p.push_back(centre + radius * Eigen::Vector2d(std::sin(a), std::cos(a)) +
                Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return p;
}

TEST(PivotFit, ShortArcWithTheRadiusFromTheBallsSize) {
  const Eigen::Vector2d centre(301, -326);
  const double radius = 542;
  // A ±8° arc (16°) and a radius prior 1 % long with a 2 % σ.
  const auto pts = arc(centre, radius, 8, 600, 0.1, 7);
  const PivotFit fit = fit_pivot(pts, RadiusPrior{1.01 * radius, 0.02 * radius});
  const Eigen::Vector2d err = fit.circle.centre_px - centre;
  EXPECT_NEAR(fit.circle.arc_deg, 16, 0.5);
  // Across the swing the arc fixes the pivot; along it, the radius does.
  EXPECT_LT(std::abs(err.x()), 3 * fit.pivot_sigma_x_px());
  EXPECT_LT(std::abs(err.y()), 3 * fit.pivot_sigma_y_px());
  EXPECT_LT(fit.pivot_sigma_x_px(), 1.0);
  EXPECT_LT(fit.pivot_sigma_y_px(), 0.02 * radius);
  EXPECT_LT(std::abs(err.y()), 0.02 * radius);
}

TEST(PivotFit, WideArcNeedsNoPrior) {
  const Eigen::Vector2d centre(960, 92);
  const auto pts = arc(centre, 744, 40, 600, 0.1, 8);
  const PivotFit fit = fit_pivot(pts, std::nullopt);
  EXPECT_LT((fit.circle.centre_px - centre).norm(), 0.5);
  EXPECT_LT((fit.circle.centre_px - centre).norm(), 3 * fit.pivot_sigma_max_px() + 0.05);
}

TEST(PivotFit, ANarrowArcWithoutARadiusIsUndetermined) {
  const auto pts = arc({480, -200}, 550, 2, 400, 0.1, 9);
  try {
    fit_pivot(pts, std::nullopt);
    FAIL() << "a ±2° arc with no radius must not place the pivot";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("undetermined"), std::string::npos) << e.what();
  }
}

// The stage's message names the keys that settle it: without apparent radii
// (or a ball size) a short swing leaves only camera.pivot_px or the ball's
// diameter.
TEST(PivotFit, UndeterminedPivotNamesTheManifestKeys) {
  testing::SyntheticCamera cam;
  cam.radius_px = 0;  // the tracker gave no radius
  const auto free = testing::synthetic_run("free", "free_swing", 0, 1.5 * kDeg, 12, 30, cam, 4);
  CameraSettings settings;
  try {
    camera_geometry({free.track}, settings);
    FAIL() << "no radius and a ±1.5° arc must not place the pivot";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("camera.pivot_px"), std::string::npos) << m;
    EXPECT_NE(m.find("apparatus.ball_diameter_m"), std::string::npos) << m;
  }
}

struct Campaign {
  std::vector<testing::SyntheticRun> runs;
  std::vector<RunTrack> tracks() const {
    std::vector<RunTrack> t;
    for (const auto& r : runs) t.push_back(r.track);
    return t;
  }
};

Campaign campaign(unsigned seed) {
  testing::SyntheticCamera cam;  // L 0.62 m at 1200 px/m, ball radius 24 px = 20 mm
  Campaign c;
  c.runs.push_back(testing::synthetic_run("free", "free_swing", 0, 12 * kDeg, 20, 30, cam, seed));
  c.runs.push_back(testing::synthetic_run("w3", "wind", 3.0, 0, 8, 30, cam, seed + 1));
  c.runs.push_back(testing::synthetic_run("w4", "wind", 4.0, 0, 8, 30, cam, seed + 2));
  c.runs.push_back(testing::synthetic_run("w5", "wind", 5.0, 0, 8, 30, cam, seed + 3));
  return c;
}

double theta_rms_deg(const RunKinematics& k, const testing::SyntheticRun& truth) {
  double ss = 0;
  for (size_t i = 0; i < k.samples.size(); ++i)
    ss += std::pow(k.samples[i].theta_rad - truth.theta_true_rad[i], 2);
  return std::sqrt(ss / k.samples.size()) / kDeg;
}

TEST(CameraShift, AStillCameraIsNeverMoved) {
  for (unsigned seed : {1u, 20u, 40u}) {
    const Campaign c = campaign(seed);
    CameraSettings settings;
    const CameraGeometry g = camera_geometry(c.tracks(), settings);
    for (size_t i = 1; i < c.runs.size(); ++i) {
      const RunKinematics k = run_kinematics(c.runs[i].track, g, settings, {});
      ASSERT_TRUE(k.reference.camera_check.has_value());
      EXPECT_FALSE(k.reference.camera_check->moved) << k.reference.camera_check->message;
    }
  }
}

TEST(CameraShift, ABumpedRunIsNoticedAndItsPivotShifted) {
  Campaign c = campaign(5);
  const Eigen::Vector2d bump(6, -4);  // the camera moved: the whole image shifts
  for (auto& s : c.runs[2].track.samples) s.x_px += bump.x(), s.y_px += bump.y();
  CameraSettings settings;
  const CameraGeometry g = camera_geometry(c.tracks(), settings);
  const RunKinematics k = run_kinematics(c.runs[2].track, g, settings, {});
  ASSERT_TRUE(k.reference.camera_check.has_value());
  const CameraShiftCheck& check = *k.reference.camera_check;
  EXPECT_TRUE(check.moved) << check.message;
  EXPECT_NE(check.message.find("the camera moved"), std::string::npos);
  EXPECT_NEAR(check.shift_px.x(), bump.x(), 0.3);
  EXPECT_NEAR(check.shift_px.y(), bump.y(), 0.3);
  EXPECT_NEAR((k.reference.pivot_px - g.pivot_px - bump).norm(), 0, 0.3);
  // θ as good as on an unmoved run; the campaign's pivot would have left the
  // run's rest 4 px short and its θ scaled by 0.5 %.
  const double rms = theta_rms_deg(k, c.runs[2]);
  const RunKinematics other = run_kinematics(c.runs[1].track, g, settings, {});
  EXPECT_LT(rms, 0.03);
  EXPECT_LT(rms, 2 * theta_rms_deg(other, c.runs[1]) + 0.005);
  // The other runs stay unmoved.
  EXPECT_FALSE(other.reference.camera_check->moved) << other.reference.camera_check->message;
}

TEST(CameraShift, WindAlongTheCircleIsNoBump) {
  // A resting ball already deflected downstream (the blower on from the first
  // frame) sits on the circle: not a moved camera.
  const Campaign c = campaign(9);
  CameraSettings settings;
  const CameraGeometry g = camera_geometry(c.tracks(), settings);
  StillStart still;
  const double a = 4 * kDeg;  // downstream
  const Eigen::Vector2d down = (*g.free_swing_rest_px - g.pivot_px).normalized();
  const Eigen::Vector2d side(down.y(), -down.x());
  const Eigen::Vector2d p =
      g.pivot_px +
      g.free_swing_radius_px * (std::cos(a) * down + g.downwind_sign * std::sin(a) * side);
  still.x_px = p.x(), still.y_px = p.y(), still.noise_px = 0.1, still.begin = 0, still.end = 60;
  const auto check = check_camera_shift(g, still);
  ASSERT_TRUE(check.has_value());
  EXPECT_FALSE(check->moved) << check->message;
  EXPECT_NEAR(check->tangential_px, g.free_swing_radius_px * a, 0.5);
  // The same offset upstream is no wind.
  const Eigen::Vector2d q =
      g.pivot_px +
      g.free_swing_radius_px * (std::cos(a) * down - g.downwind_sign * std::sin(a) * side);
  still.x_px = q.x(), still.y_px = q.y();
  EXPECT_TRUE(check_camera_shift(g, still)->moved);
}

}  // namespace
}  // namespace windbob::kinematics
