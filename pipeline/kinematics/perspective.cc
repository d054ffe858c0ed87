#include "pipeline/kinematics/perspective.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace windbob::kinematics {

namespace {
double square_depth_m(const Intrinsics& k, double length_m, double length_px) {
  if (!(length_px > 0) || !(length_m > 0))
    throw std::invalid_argument("perspective: pivot → rest length must be > 0");
  return k.focal_px * length_m / length_px;
}
}  // namespace

PerspectiveSolver::PerspectiveSolver(const Intrinsics& intrinsics, const Eigen::Vector2d& pivot_px,
                                     const Eigen::Vector2d& down, int downwind_sign,
                                     double length_m, double length_px)
    : PerspectiveSolver(intrinsics, pivot_px, down, downwind_sign, length_m,
                        square_depth_m(intrinsics, length_m, length_px),
                        Eigen::Matrix3d::Identity()) {}

PerspectiveSolver::PerspectiveSolver(const Intrinsics& intrinsics, const Eigen::Vector2d& pivot_px,
                                     const Eigen::Vector2d& down, int downwind_sign,
                                     double length_m, double pivot_depth_m,
                                     const Eigen::Matrix3d& rotation)
    : k_(intrinsics), rotation_(rotation), sign_(downwind_sign >= 0 ? 1 : -1), length_m_(length_m) {
  if (!(k_.focal_px > 0)) throw std::invalid_argument("perspective: focal length must be > 0 px");
  if (!(pivot_depth_m > 0) || !(length_m > 0))
    throw std::invalid_argument("perspective: the pivot's depth and L must be > 0");
  const double depth = pivot_depth_m;
  pivot_cam_ << depth * (pivot_px - k_.principal_px) / k_.focal_px, depth;
  const Eigen::Vector2d d = down.normalized();
  down_cam_ << d.x(), d.y(), 0;
  side_cam_ << d.y(), -d.x(), 0;
  // World y in camera coordinates, B R ŷ (the square camera: sign · optical axis).
  const Eigen::Vector3d ry = rotation_.col(1);
  plane_normal_cam_ =
      sign_ * ry.x() * side_cam_ + sign_ * ry.y() * Eigen::Vector3d(0, 0, 1) - ry.z() * down_cam_;
}

BallPosition PerspectiveSolver::solve(const Eigen::Vector2d& px) const {
  // Ray s·r from the camera centre; |s r − P|² = L²:
  //   s² |r|² − 2 s r·P + |P|² − L² = 0.
  Eigen::Vector3d ray;
  ray << (px - k_.principal_px) / k_.focal_px, 1;
  const double a = ray.squaredNorm(), b = ray.dot(pivot_cam_);
  const double c = pivot_cam_.squaredNorm() - length_m_ * length_m_;
  const double disc = b * b - a * c;
  BallPosition out;
  const Eigen::Vector3d& n = plane_normal_cam_;
  double s = n.dot(pivot_cam_) / n.dot(ray);  // a miss: where the ray crosses the swing plane
  if (disc >= 0) {
    const double root = std::sqrt(disc);
    // Both roots; keep the one nearer the swing plane (along its normal).
    // (b ± root)/a in the stable form.
    const double q = b + std::copysign(root, b);
    const double s1 = q / a, s2 = c / q;
    const double z = n.dot(pivot_cam_);
    s = std::abs(s1 * n.dot(ray) - z) <= std::abs(s2 * n.dot(ray) - z) ? s1 : s2;
  } else {
    out.grazing = true;
  }
  Eigen::Vector3d r = s * ray - pivot_cam_;
  if (out.grazing) r *= length_m_ / r.norm();  // in the plane, at the string's length
  // Camera → world: q = Bᵀ r is x = sign·(r·side), y = sign·r_z (so that
  // y = z × x), z = −r·down; then p = Rᵀ q undoes the pose.
  const Eigen::Vector3d q_m(sign_ * r.dot(side_cam_), sign_ * r.z(), -r.dot(down_cam_));
  out.p_m = rotation_.transpose() * q_m;
  out.theta_xz_rad = std::atan2(out.p_m.x(), -out.p_m.z());
  out.phi_rad =
      out.grazing ? std::numeric_limits<double>::quiet_NaN() : std::atan2(out.p_m.y(), out.p_m.x());
  return out;
}

Eigen::Vector3d PerspectiveSolver::to_camera(const Eigen::Vector3d& p_world_m) const {
  const Eigen::Vector3d depth_axis(0, 0, 1);
  const Eigen::Vector3d p_m = rotation_ * p_world_m;
  return pivot_cam_ + sign_ * p_m.x() * side_cam_ + sign_ * p_m.y() * depth_axis -
         p_m.z() * down_cam_;
}

Eigen::Vector3d PerspectiveSolver::camera_centre_m() const {
  // c = P + B R p vanishes at the centre: p = −Rᵀ Bᵀ P.
  const Eigen::Vector3d r = -pivot_cam_;
  const Eigen::Vector3d q(sign_ * r.dot(side_cam_), sign_ * r.z(), -r.dot(down_cam_));
  return rotation_.transpose() * q;
}

Eigen::Vector2d PerspectiveSolver::project(const Eigen::Vector3d& p_m) const {
  const Eigen::Vector3d c = to_camera(p_m);
  return k_.principal_px + k_.focal_px * Eigen::Vector2d(c.x() / c.z(), c.y() / c.z());
}

}  // namespace windbob::kinematics
