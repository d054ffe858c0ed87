#include "pipeline/kinematics/run_kinematics.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace windbob::kinematics {

RunKinematics run_kinematics(const RunTrack& run, const CameraGeometry& campaign_camera,
                             const CameraSettings& settings,
                             const signal::DerivativeOptions& filter) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  RunKinematics out;
  out.filter = filter;
  RunReference& ref = out.reference;
  CameraGeometry camera = campaign_camera;
  ref.rest_px = camera.rest_px;
  ref.rest_source = "campaign";
  const auto still = find_still_start(run.samples, settings.still);
  if (still && run.kind == "wind") {
    ref.camera_check = check_camera_shift(camera, *still);
    if (ref.camera_check && ref.camera_check->moved) {
      // The camera's translation moves the pivot and the rest alike.
      camera.pivot_px += ref.camera_check->shift_px;
      camera.rest_px += ref.camera_check->shift_px;
      if (camera.free_swing_rest_px) *camera.free_swing_rest_px += ref.camera_check->shift_px;
    }
  }
  ref.pivot_px = camera.pivot_px;
  if (still) {
    ref.rest_radius_px = still->radius_px;
    const Eigen::Vector2d p(still->x_px, still->y_px);
    const double off_vertical = image_angle_rad(camera.pivot_px, camera.down(), p);
    if (std::abs(off_vertical) <= settings.rest_max_angle_deg * std::numbers::pi / 180) {
      ref.rest_px = p;
      ref.rest_source = "still_start";
    } else {
      ref.rest_radius_px.reset();  // held away from the vertical: not the rest radius
    }
  }
  ref.length_px = (ref.rest_px - camera.pivot_px).norm();
  ref.pixels_per_m = ref.length_px / settings.length_m;
  if (camera.pivot_fit && ref.length_px > 0) {
    const Eigen::Vector2d along = (ref.rest_px - camera.pivot_px).normalized();
    ref.theta_scale_sigma =
        std::sqrt(std::max(0.0, along.dot(camera.pivot_fit->pivot_cov_px2 * along))) /
        ref.length_px;
  }

  const Eigen::Vector2d down = (ref.rest_px - camera.pivot_px).normalized();
  std::optional<PerspectiveSolver> solver;
  if (settings.intrinsics && camera.pose && looks_oblique(*camera.pose)) {
    // The pose's roll was fitted against the campaign's vertical: keep that one.
    solver.emplace(*settings.intrinsics, camera.pivot_px, camera.down(), camera.downwind_sign,
                   settings.length_m, camera.pose->pivot_depth_m, camera.pose->rotation());
    ref.pivot_depth_m = solver->pivot_depth_m();
    ref.camera_centre_m = solver->camera_centre_m();
  } else if (settings.intrinsics) {
    solver.emplace(*settings.intrinsics, camera.pivot_px, down, camera.downwind_sign,
                   settings.length_m, ref.length_px);
    ref.pivot_depth_m = solver->pivot_depth_m();
    ref.camera_centre_m = solver->camera_centre_m();
  }
  // θ's 1σ at image point b: the centre's σ across the string over its length
  // in pixels, and the pivot's covariance through θ = ∠(b − pivot) − ∠(rest −
  // pivot), whose gradient in the pivot is e⊥(rest)/ℓ_rest − e⊥(b)/ℓ_b. The
  // image-plane form serves with intrinsics too (the perspective solve changes
  // it by the foreshortening only).
  const Eigen::Matrix2d pivot_cov =
      camera.pivot_fit ? camera.pivot_fit->pivot_cov_px2 : Eigen::Matrix2d::Zero();
  const auto across = [](const Eigen::Vector2d& r) {
    return Eigen::Vector2d(-r.y(), r.x()) / r.squaredNorm();  // e⊥ / ℓ
  };
  const Eigen::Vector2d rest_grad = across(ref.rest_px - camera.pivot_px);
  const auto theta_sigma = [&](const BallSample& s) {
    if (!(s.sigma_px > 0)) return kNaN;
    const Eigen::Vector2d r = Eigen::Vector2d(s.x_px, s.y_px) - camera.pivot_px;
    const double l = r.norm();
    if (!(l > 0)) return kNaN;
    const Eigen::Vector2d g = rest_grad - across(r);
    return std::sqrt(s.sigma_px * s.sigma_px / (l * l) + g.dot(pivot_cov * g));
  };
  std::vector<double> t, theta, phi;
  std::vector<Eigen::Vector3d> position(run.samples.size(), Eigen::Vector3d::Constant(kNaN));
  t.reserve(run.samples.size());
  theta.reserve(run.samples.size());
  phi.reserve(run.samples.size());
  for (size_t i = 0; i < run.samples.size(); ++i) {
    const BallSample& s = run.samples[i];
    t.push_back(s.t_s);
    if (!s.seen) {
      theta.push_back(kNaN);
      phi.push_back(kNaN);
    } else if (solver) {
      const BallPosition b = solver->solve({s.x_px, s.y_px});
      theta.push_back(b.theta_xz_rad);
      phi.push_back(b.phi_rad);
      if (!b.grazing) position[i] = b.p_m;
      out.n_grazing += b.grazing;
    } else {
      theta.push_back(camera.downwind_sign *
                      image_angle_rad(camera.pivot_px, down, {s.x_px, s.y_px}));
      phi.push_back(kNaN);
    }
  }
  const signal::Derivatives d = signal::differentiate(t, theta, filter);
  out.sample_rate_hz = d.sample_rate_hz;
  out.samples.resize(run.samples.size());
  for (size_t k = 0; k < run.samples.size(); ++k) {
    AngleSample& a = out.samples[k];
    a.frame = run.samples[k].frame;
    a.t_s = t[k];
    a.theta_rad = theta[k];
    a.theta_dot_rad_s = d.first[k];
    a.theta_ddot_rad_s2 = d.second[k];
    a.phi_rad = phi[k];
    a.p_m = position[k];
    if (run.samples[k].seen) a.sigma_theta_rad = theta_sigma(run.samples[k]);
  }
  return out;
}

}  // namespace windbob::kinematics
