// The camera pose against the synthetic webcam (datasets/camera.h), whose
// orbit about the pivot is the independent truth: a free swing's arc projected
// by a panned or tilted camera (with seeded pixel noise) gives back the pan and
// tilt within their stated tolerances, and the posed ray–sphere solve gives
// back θ_xz and φ of points off the plane. With no pose the solve is today's
// square solve, bit for bit (the square formulas are written out below).

#include "pipeline/kinematics/camera_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "datasets/camera.h"
#include "pipeline/kinematics/perspective.h"

namespace windbob::kinematics {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kL = 0.60;

Eigen::Vector3d on_sphere(double theta, double phi) {
  return kL * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              -std::cos(theta));
}

// The square solve as it was before poses existed: depth f L / ℓ, the root
// nearer the pivot's depth, world axes from `down` and the sign.
Eigen::Vector3d square_solve(const Intrinsics& k, const Eigen::Vector2d& pivot_px,
                             const Eigen::Vector2d& down, int sign, double length_px,
                             const Eigen::Vector2d& px) {
  const double depth = k.focal_px * kL / length_px;
  Eigen::Vector3d pivot;
  pivot << depth * (pivot_px - k.principal_px) / k.focal_px, depth;
  const Eigen::Vector2d d = down.normalized();
  const Eigen::Vector3d down_cam(d.x(), d.y(), 0), side_cam(d.y(), -d.x(), 0);
  Eigen::Vector3d ray;
  ray << (px - k.principal_px) / k.focal_px, 1;
  const double a = ray.squaredNorm(), b = ray.dot(pivot), c = pivot.squaredNorm() - kL * kL;
  const double disc = b * b - a * c;
  double s = pivot.z() / ray.z();
  if (disc >= 0) {
    const double q = b + std::copysign(std::sqrt(disc), b);
    const double s1 = q / a, s2 = c / q;
    s = std::abs(s1 * ray.z() - pivot.z()) <= std::abs(s2 * ray.z() - pivot.z()) ? s1 : s2;
  }
  Eigen::Vector3d r = s * ray - pivot;
  if (disc < 0) r *= kL / r.norm();
  return {sign * r.dot(side_cam), sign * r.z(), -r.dot(down_cam)};
}

TEST(CameraPose, NoPoseIsTheSquareSolveExactly) {
  for (double roll_deg : {0.0, 3.0}) {
    const synth::PinholeCamera cam = synth::make_campaign_camera(1920, 1080, roll_deg);
    const Intrinsics k{cam.focal_px, cam.principal_px};
    const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
    const Eigen::Vector2d rest = cam.project({0, 0, -kL});
    for (int sign : {+1, -1}) {
      const PerspectiveSolver solver(k, pivot, rest - pivot, sign, kL, (rest - pivot).norm());
      // Through the pose constructor with a zero pose: the same numbers again.
      const PerspectiveSolver posed(k, pivot, rest - pivot, sign, kL, solver.pivot_depth_m(),
                                    CameraPose{}.rotation());
      for (double theta_deg : {0.0, 7.0, 33.0, 80.0})
        for (double phi_deg : {0.0, 15.0, -40.0}) {
          const Eigen::Vector2d px = cam.project(on_sphere(theta_deg * kDeg, phi_deg * kDeg));
          const Eigen::Vector3d want =
              square_solve(k, pivot, rest - pivot, sign, (rest - pivot).norm(), px);
          for (const PerspectiveSolver* s : {&solver, &posed}) {
            const Eigen::Vector3d got = s->solve(px).p_m;
            EXPECT_EQ(got.x(), want.x());
            EXPECT_EQ(got.y(), want.y());
            EXPECT_EQ(got.z(), want.z());
          }
        }
      // A ray that misses the sphere too.
      const Eigen::Vector2d far = pivot + 1.2 * (rest - pivot).norm() * Eigen::Vector2d(1, 0.2);
      EXPECT_EQ(solver.solve(far).p_m.x(),
                square_solve(k, pivot, rest - pivot, sign, (rest - pivot).norm(), far).x());
    }
  }
}

struct PoseCase {
  double pan_deg, tilt_deg;
  int width_px, height_px;
};

// The free swing's arc (θ over ±80°, in the plane y = 0) as the oblique camera
// films it, each centre with 0.15 px of seeded noise (the tracker's on a still ball
// is ~0.05 px; blurred ones more).
PoseFitInput free_swing(const synth::PinholeCamera& cam, uint64_t seed) {
  PoseFitInput in;
  in.intrinsics = {cam.focal_px, cam.principal_px};
  in.pivot_px = cam.project(Eigen::Vector3d::Zero());
  const Eigen::Vector2d rest = cam.project({0, 0, -kL});
  in.down = (rest - in.pivot_px).normalized();
  in.downwind_sign = 1;
  in.length_m = kL;
  in.initial_depth_m = cam.focal_px * kL / (rest - in.pivot_px).norm();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.15);
  for (int i = 0; i < 1500; ++i) {
    const double theta = 80 * kDeg * std::sin(0.0123 * i * 2 * std::numbers::pi);
    in.centres_px.push_back(cam.project(on_sphere(theta, 0)) +
                            Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return in;
}

TEST(CameraPose, RecoversPanAndTiltOfTheSyntheticCameraFromTheFreeSwing) {
  // Tolerances: 0.05° on pan and tilt at 1080p, 0.1° at 640×360 (the same
  // pixel noise is three times larger there); the fit's own σ must cover the
  // error within 4σ (an honest σ).
  for (const PoseCase c :
       {PoseCase{0, 10, 1920, 1080}, PoseCase{10, 0, 1920, 1080}, PoseCase{-6, 8, 1920, 1080},
        PoseCase{0, 0, 1920, 1080}, PoseCase{0, 10, 640, 360}}) {
    SCOPED_TRACE(::testing::Message() << "pan " << c.pan_deg << "°, tilt " << c.tilt_deg << "°, "
                                      << c.width_px << " px");
    const synth::PinholeCamera cam =
        synth::make_campaign_camera(c.width_px, c.height_px, 0, {}, c.pan_deg, c.tilt_deg);
    const CameraPose pose = fit_camera_pose(free_swing(cam, 7));
    const double tol_deg = c.width_px >= 1920 ? 0.05 : 0.1;
    std::printf("%d px, pan %+.1f° tilt %+.1f°: fitted pan %+.3f ± %.3f°, tilt %+.3f ± %.3f°\n",
                c.width_px, c.pan_deg, c.tilt_deg, pose.pan_rad / kDeg, pose.pan_sigma_rad / kDeg,
                pose.tilt_rad / kDeg, pose.tilt_sigma_rad / kDeg);
    EXPECT_NEAR(pose.pan_rad / kDeg, c.pan_deg, tol_deg);
    EXPECT_NEAR(pose.tilt_rad / kDeg, c.tilt_deg, tol_deg);
    EXPECT_LT(std::abs(pose.tilt_rad / kDeg - c.tilt_deg), 4 * pose.tilt_sigma_rad / kDeg + 1e-3);
    EXPECT_LT(std::abs(pose.pan_rad / kDeg - c.pan_deg), 4 * pose.pan_sigma_rad / kDeg + 1e-3);
    // The pivot's depth: the camera's distance along its optical axis.
    const double depth_true = cam.to_camera(Eigen::Vector3d::Zero()).z();
    EXPECT_NEAR(pose.pivot_depth_m, depth_true, 2e-3 * depth_true);
    EXPECT_GT(pose.rms_px, 0.1);
    EXPECT_LT(pose.rms_px, 0.3);

    // Posed solve: points off the plane (a yawed wind's deflection) come back
    // with their θ_xz and φ.
    const Eigen::Vector2d pivot = cam.project(Eigen::Vector3d::Zero());
    const Eigen::Vector2d rest = cam.project({0, 0, -kL});
    const PerspectiveSolver solver({cam.focal_px, cam.principal_px}, pivot, rest - pivot, 1, kL,
                                   pose.pivot_depth_m, pose.rotation());
    for (double theta_deg : {10.0, 25.0, 40.0})
      for (double phi_deg : {0.0, 20.0, 45.0}) {
        const Eigen::Vector3d p = on_sphere(theta_deg * kDeg, phi_deg * kDeg);
        const BallPosition b = solver.solve(cam.project(p));
        ASSERT_FALSE(b.grazing);
        EXPECT_NEAR(b.theta_xz_rad / kDeg, std::atan2(p.x(), -p.z()) / kDeg, tol_deg);
        // φ's error is the pose's over sin θ at most.
        EXPECT_NEAR(b.phi_rad / kDeg, phi_deg, 2 * tol_deg / std::sin(theta_deg * kDeg));
      }
  }
}

}  // namespace
}  // namespace windbob::kinematics
