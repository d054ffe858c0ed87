#include "pipeline/kinematics/camera_pose.h"

#include <cmath>
#include <numbers>

#include <ceres/ceres.h>

#include <algorithm>
#include <stdexcept>

#include "pipeline/kinematics/dense_solve.h"

namespace windbob::kinematics {

Eigen::Matrix3d CameraPose::rotation() const { return pose_rotation(pan_rad, tilt_rad); }

Eigen::Matrix3d square_basis(const Eigen::Vector2d& down, int downwind_sign) {
  const Eigen::Vector2d d = down.normalized();
  const double s = downwind_sign >= 0 ? 1.0 : -1.0;
  Eigen::Matrix3d b;
  b.col(0) << s * d.y(), -s * d.x(), 0;  // x: the downwind side of the image
  b.col(1) << 0, 0, s;                   // y: along the optical axis (y = z × x)
  b.col(2) << -d.x(), -d.y(), 0;         // z: up, against `down`
  return b;
}

namespace {

// One free-swing centre: its ray meets the trial swing plane at a point whose
// distance from the pivot should be L.
struct OnCircleResidual {
  Eigen::Vector3d ray;        // ((u − c) / f, 1)
  Eigen::Vector3d pivot_ray;  // the pivot pixel's ray, P = D · pivot_ray
  Eigen::Matrix3d basis;
  double length_m, px_per_m;

  template <typename T>
  bool operator()(const T* angles, const T* depth, T* residual) const {
    const Eigen::Matrix<T, 3, 3> r = pose_rotation(angles[0], angles[1]);
    const Eigen::Matrix<T, 3, 1> normal = basis.cast<T>() * r.col(1);  // world y in the camera
    const Eigen::Matrix<T, 3, 1> pivot = depth[0] * pivot_ray.cast<T>();
    const Eigen::Matrix<T, 3, 1> ray_t = ray.cast<T>();
    const T s = normal.dot(pivot) / normal.dot(ray_t);
    const Eigen::Matrix<T, 3, 1> rel = s * ray_t - pivot;
    residual[0] = (rel.norm() - T(length_m)) * T(px_per_m);
    return true;
  }
};

}  // namespace

CameraPose fit_camera_pose(const PoseFitInput& in) {
  if (in.centres_px.size() < 20)
    throw std::invalid_argument("camera pose: the free swing has fewer than 20 ball centres");
  if (!(in.intrinsics.focal_px > 0) || !(in.length_m > 0) || !(in.initial_depth_m > 0))
    throw std::invalid_argument("camera pose: focal length, L and the initial depth must be > 0");
  const double f = in.intrinsics.focal_px;
  const Eigen::Matrix3d basis = square_basis(in.down, in.downwind_sign);
  Eigen::Vector3d pivot_ray;
  pivot_ray << (in.pivot_px - in.intrinsics.principal_px) / f, 1;
  const double px_per_m = f / in.initial_depth_m;

  // At most ~2000 centres, evenly over the swing: more adds time, not information.
  const size_t step = std::max<size_t>(1, in.centres_px.size() / 2000);
  double angles[2] = {0, 0};
  double depth = in.initial_depth_m;
  ceres::Problem problem;
  int n = 0;
  for (size_t i = 0; i < in.centres_px.size(); i += step, ++n) {
    Eigen::Vector3d ray;
    ray << (in.centres_px[i] - in.intrinsics.principal_px) / f, 1;
    auto* cost = new ceres::AutoDiffCostFunction<OnCircleResidual, 1, 2, 1>(
        new OnCircleResidual{ray, pivot_ray, basis, in.length_m, px_per_m});
    problem.AddResidualBlock(cost, new ceres::HuberLoss(1.0), angles, &depth);
  }
  problem.SetParameterLowerBound(&depth, 0, 0.2 * in.initial_depth_m);
  const ceres::Solver::Summary summary = solve_dense(problem);
  if (!summary.IsSolutionUsable())
    throw std::invalid_argument("camera pose: the fit failed: " + summary.BriefReport());

  CameraPose pose;
  pose.pan_rad = angles[0];
  pose.tilt_rad = angles[1];
  pose.pivot_depth_m = depth;
  pose.n_points = n;
  pose.solver_report = summary.BriefReport();
  // Residual scatter (plain, without the loss) scales the covariance.
  double sq = 0;
  {
    std::vector<double> res;
    ceres::Problem::EvaluateOptions eval;
    eval.apply_loss_function = false;
    problem.Evaluate(eval, nullptr, &res, nullptr, nullptr);
    for (double r : res) sq += r * r;
  }
  pose.rms_px = std::sqrt(sq / std::max(1, n));
  const double var = sq / std::max(1, n - 3);
  ceres::Covariance::Options copt;
  ceres::Covariance cov(copt);
  std::vector<std::pair<const double*, const double*>> blocks = {{angles, angles},
                                                                 {&depth, &depth}};
  if (cov.Compute(blocks, &problem)) {
    double ca[4], cd = 0;
    cov.GetCovarianceBlock(angles, angles, ca);
    cov.GetCovarianceBlock(&depth, &depth, &cd);
    // Ceres's covariance assumes unit residual variance (of the loss-weighted residuals).
    pose.pan_sigma_rad = std::sqrt(std::max(0.0, ca[0] * var));
    pose.tilt_sigma_rad = std::sqrt(std::max(0.0, ca[3] * var));
    pose.pivot_depth_sigma_m = std::sqrt(std::max(0.0, cd * var));
  }
  return pose;
}

bool looks_oblique(const CameraPose& pose) {
  const double limit_rad = kObliquePoseDeg * std::numbers::pi / 180;
  const auto beyond = [&](double angle_rad, double sigma_rad) {
    return std::abs(angle_rad) > limit_rad && std::abs(angle_rad) > 3 * sigma_rad;
  };
  return beyond(pose.pan_rad, pose.pan_sigma_rad) || beyond(pose.tilt_rad, pose.tilt_sigma_rad);
}

}  // namespace windbob::kinematics
