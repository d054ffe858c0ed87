// The ray–sphere solve against an independent pinhole projection (the synthetic
// webcam of datasets/camera.h): points of the sphere |p| = L projected by that
// camera come back as the same 3-D points, θ_xz and φ, for rolled cameras and for
// a camera on the other side of the swing plane (downwind to the image left).

#include "pipeline/kinematics/perspective.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "datasets/camera.h"
#include "pipeline/kinematics/camera_geometry.h"

namespace windbob::kinematics {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kL = 0.60;

Eigen::Vector3d on_sphere(double theta, double phi) {
  return kL * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              -std::cos(theta));
}

// What kinematics knows of a camera: the pivot and rest pixels (the ball at rest
// hangs on the vertical in the swing plane) and the intrinsics.
PerspectiveSolver solver_for(const synth::PinholeCamera& cam, int downwind_sign) {
  const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
  const Eigen::Vector2d rest = cam.project({0, 0, -kL});
  return PerspectiveSolver({cam.focal_px, cam.principal_px}, pivot, (rest - pivot).normalized(),
                           downwind_sign, kL, (rest - pivot).norm());
}

void expect_round_trip(const synth::PinholeCamera& cam, int downwind_sign) {
  const PerspectiveSolver solver = solver_for(cam, downwind_sign);
  EXPECT_NEAR(solver.pivot_depth_m(), std::abs(cam.centre_m.y()), 1e-12);
  for (double theta_deg : {0.5, 5.0, 20.0, 35.0, 60.0, 84.0})
    for (double phi_deg : {-20.0, -3.0, 0.0, 1.0, 10.0, 25.0, 160.0, 180.0}) {
      const Eigen::Vector3d p = on_sphere(theta_deg * kDeg, phi_deg * kDeg);
      // The solve's domain: within 0.1 m of the swing plane (the ray's other
      // intersection lies ≥ 0.23 m nearer the camera for this camera).
      if (std::abs(p.y()) > 0.1) continue;
      const BallPosition b = solver.solve(cam.project(p));
      SCOPED_TRACE(::testing::Message() << "θ " << theta_deg << "°, φ " << phi_deg << "°");
      EXPECT_FALSE(b.grazing);
      EXPECT_NEAR((b.p_m - p).norm(), 0, 1e-9);
      EXPECT_NEAR(b.theta_xz_rad, std::atan2(p.x(), -p.z()), 1e-9);
      EXPECT_NEAR(std::remainder(b.phi_rad - phi_deg * kDeg, 2 * std::numbers::pi), 0, 1e-9);
      // And the solver's own projection is the camera's.
      EXPECT_NEAR((solver.project(p) - cam.project(p)).norm(), 0, 1e-9);
    }
}

TEST(PerspectiveSolver, RecoversSpherePointsProjectedByTheSyntheticCamera) {
  expect_round_trip(synth::make_campaign_camera(1920, 1080, 0), +1);
  expect_round_trip(synth::make_campaign_camera(480, 270, 0), +1);
}

TEST(PerspectiveSolver, RollIsTheRestDirection) {
  expect_round_trip(synth::make_campaign_camera(1920, 1080, 1.5), +1);
  expect_round_trip(synth::make_campaign_camera(1920, 1080, -4), +1);
}

// A camera on the +y side looking along −y: downwind is the image's left and
// world +y points towards the camera.
TEST(PerspectiveSolver, CameraOnTheOtherSideSeesDownwindToTheLeft) {
  synth::PinholeCamera cam = synth::make_campaign_camera(1920, 1080, 0);
  cam.centre_m.y() = -cam.centre_m.y();
  Eigen::Matrix3d w2c;
  w2c << -1, 0, 0, 0, 0, -1, 0, -1, 0;
  cam.world_to_camera = w2c;
  ASSERT_LT(cam.project({0.1, 0, -kL}).x(), cam.project({0, 0, -kL}).x());
  expect_round_trip(cam, -1);
}

// The issue it solves: 7 mm towards the camera at 20° of deflection moves the
// image angle about the pivot by about 0.1°, the solve by nothing.
TEST(PerspectiveSolver, ImageAngleAboutThePivotIsBiasedOffThePlaneTheSolveIsNot) {
  const synth::PinholeCamera cam = synth::make_campaign_camera(1920, 1080, 0);
  const PerspectiveSolver solver = solver_for(cam, +1);
  const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
  const Eigen::Vector3d in_plane = on_sphere(20 * kDeg, 0);
  // Same θ_xz, moved towards the camera along the sphere.
  const double y = -0.007;
  const double rxz = std::sqrt(kL * kL - y * y);
  const Eigen::Vector3d off(rxz * std::sin(20 * kDeg), y, -rxz * std::cos(20 * kDeg));
  const double image_in = image_angle_rad(pivot, {0, 1}, cam.project(in_plane));
  const double image_off = image_angle_rad(pivot, {0, 1}, cam.project(off));
  EXPECT_NEAR(image_in, 20 * kDeg, 1e-9);                   // in the plane: exact
  EXPECT_GT(std::abs(image_off - 20 * kDeg), 0.05 * kDeg);  // off it: perspective
  const BallPosition b = solver.solve(cam.project(off));
  EXPECT_NEAR(b.theta_xz_rad, 20 * kDeg, 1e-9);
  EXPECT_NEAR(b.p_m.y(), y, 1e-9);
  EXPECT_NEAR(b.phi_rad, std::atan2(y, off.x()), 1e-9);
}

// A ray that misses the sphere (a length error, noise) is flagged and taken in
// the swing plane: θ_xz is the image angle about the pivot, φ unmeasured.
TEST(PerspectiveSolver, ARayMissingTheSphereIsFlaggedAndFinite) {
  const synth::PinholeCamera cam = synth::make_campaign_camera(1920, 1080, 0);
  const PerspectiveSolver solver = solver_for(cam, +1);
  const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
  const Eigen::Vector2d beyond = pivot + 1.2 * (cam.project(on_sphere(30 * kDeg, 0)) - pivot);
  const BallPosition b = solver.solve(beyond);
  EXPECT_TRUE(b.grazing);
  EXPECT_NEAR(b.theta_xz_rad, 30 * kDeg, 1e-9);
  EXPECT_NEAR(b.p_m.norm(), kL, 1e-12);
  EXPECT_NEAR(b.p_m.y(), 0, 1e-12);
  EXPECT_TRUE(std::isnan(b.phi_rad));
}

}  // namespace
}  // namespace windbob::kinematics
