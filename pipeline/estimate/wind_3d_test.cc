// The 3-D estimators against the reference simulator (datasets/reference, its
// own Lagrangian code): a ball blown by a steady wind yawed 0°, 20° and 45°
// out of the camera's plane, filmed by a pinhole camera (seeded 0.1 px noise on
// the image, then kinematics' ray–sphere solve) — the equilibrium and EKF
// estimates (and the RTS smoother's) over the last 10 s meet the true speed and
// direction; the planar
// equilibrium estimator on the same run reads low by the in-plane share.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "datasets/reference/reference_pendulum.h"
#include "pipeline/estimate/ekf_3d.h"
#include "pipeline/estimate/equilibrium_3d.h"
#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/estimate/rts_3d.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/kinematics/perspective.h"

namespace windbob::estimate {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct YawedRun {
  PositionHistory history;
  std::vector<double> theta_xz_rad;  // as kinematics would store it (planar input)
  model::ParamsD params;
};

// 20 s at 30 fps: still 2 s, the wind ramps up over 1 s to `speed` at `yaw`.
YawedRun yawed_run(double speed_m_s, double yaw_deg, uint64_t seed) {
  reference::Physics physics;
  physics.drag_coefficient = 0.5;
  YawedRun out;
  out.params = base_params_of(physics);
  const Eigen::Vector2d w =
      speed_m_s * Eigen::Vector2d(std::cos(yaw_deg * kDeg), std::sin(yaw_deg * kDeg));
  const reference::WindFn wind = [w](double t) {
    const double u = std::clamp(t - 2.0, 0.0, 1.0);
    return Eigen::Vector2d(w * 0.5 * (1 - std::cos(std::numbers::pi * u)));
  };
  const double L = physics.length_m;
  reference::Simulator sim(physics, wind, reference::state_from_angles(L, 0, 0, 0, 0), 0);
  // The default 1080p camera's geometry: 1.28 m from the plane, pivot at row 92.
  const double f = 1664, depth = 1.28;
  const kinematics::PerspectiveSolver cam({f, {960, 540}}, {960, 92}, {0, 1}, +1, L, f * L / depth);
  out.history.camera_centre_m = cam.camera_centre_m();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, 0.1);
  for (int k = 0; k < 600; ++k) {
    const double t = k / 30.0;
    sim.advance_to(t);
    const Eigen::Vector3d p = sim.sample().p_m;
    const kinematics::BallPosition b =
        cam.solve(cam.project(p) + Eigen::Vector2d(noise(rng), noise(rng)));
    out.history.frame.push_back(k);
    out.history.t_s.push_back(t);
    out.history.p_m.push_back(b.grazing ? Eigen::Vector3d::Constant(std::nan("")) : b.p_m);
    out.theta_xz_rad.push_back(b.theta_xz_rad);
  }
  return out;
}

struct WindowMean {
  double speed = 0, dir = 0;
};
WindowMean last_10s(const WindVectorSeries& s) {
  WindowMean m;
  int n = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s.t_s[k] >= s.t_s.back() - 10 && std::isfinite(s.speed_m_s[k]) &&
        std::isfinite(s.dir_deg[k])) {
      m.speed += s.speed_m_s[k];
      m.dir += s.dir_deg[k];
      ++n;
    }
  m.speed /= n;
  m.dir /= n;
  return m;
}

TEST(Wind3d, EquilibriumAndEkfMeetTheYawedWindsSpeedAndDirection) {
  const double speed = 4.5;
  for (double yaw : {0.0, 20.0, 45.0}) {
    SCOPED_TRACE(::testing::Message() << "yaw " << yaw << "°");
    const YawedRun run = yawed_run(speed, yaw, 11);
    const WindowMean eq = last_10s(estimate_equilibrium_3d(run.params, run.history));
    const Ekf3dPass pass = run_ekf_3d(run.params, run.history);
    const WindowMean ekf = last_10s(ekf_3d_wind(run.history, pass));
    const WindowMean rts = last_10s(smoothed_wind_3d(run.history, pass));
    // The planar equilibrium on θ_xz: tan θ_xz = tan θ cos ψ reads low.
    double planar = 0;
    int n = 0;
    for (std::size_t k = 0; k < run.theta_xz_rad.size(); ++k)
      if (run.history.t_s[k] >= run.history.t_s.back() - 10) {
        planar += wind_from_equilibrium(run.params, run.theta_xz_rad[k]);
        ++n;
      }
    planar /= n;
    std::printf(
        "yaw %4.1f°: equilibrium_3d %.4f m/s %+.3f°, ekf_3d %.4f m/s %+.3f° (NIS %.2f, "
        "image noise %.2g), smoothed %.4f m/s %+.3f°, planar equilibrium %.4f m/s\n",
        yaw, eq.speed, eq.dir, ekf.speed, ekf.dir, pass.mean_nis, pass.image_noise, rts.speed,
        rts.dir, planar);
    // Steady wind, no gusts: each within 0.5 % and 0.5° of the truth.
    EXPECT_NEAR(eq.speed, speed, 0.005 * speed);
    EXPECT_NEAR(eq.dir, yaw, 0.5);
    EXPECT_NEAR(ekf.speed, speed, 0.005 * speed);
    EXPECT_NEAR(ekf.dir, yaw, 0.5);
    EXPECT_NEAR(rts.speed, speed, 0.005 * speed);
    EXPECT_NEAR(rts.dir, yaw, 0.5);
    EXPECT_NEAR(pass.mean_nis, 1.0, 0.5);
    // The planar reading is low by √cos ψ to first order (tan θ ∝ W²); at 45° by ≈ 16 %.
    if (yaw > 0) {
      EXPECT_LT(planar, speed * (1 - 0.5 * (1 - std::cos(yaw * kDeg))));
    }
  }
}

}  // namespace
}  // namespace windbob::estimate
