#include "pipeline/kinematics/camera_shift.h"

#include <cmath>

#include <fmt/format.h>

namespace windbob::kinematics {

std::optional<CameraShiftCheck> check_camera_shift(const CameraGeometry& g, const StillStart& still,
                                                   const CameraShiftOptions& options) {
  if (!g.free_swing_rest_px || !(g.free_swing_radius_px > 0)) return std::nullopt;
  const Eigen::Vector2d p(still.x_px, still.y_px);
  const Eigen::Vector2d bottom = *g.free_swing_rest_px;
  const Eigen::Vector2d down = (bottom - g.pivot_px).normalized();
  CameraShiftCheck c;
  c.radial_px = (p - g.pivot_px).norm() - g.free_swing_radius_px;
  c.tangential_px = g.downwind_sign * image_angle_rad(g.pivot_px, down, p) * g.free_swing_radius_px;
  const double n = static_cast<double>(std::max<size_t>(1, still.end - still.begin));
  double var = still.noise_px * still.noise_px / n;
  if (g.pivot_fit) var += std::pow(g.pivot_fit->radial_sigma_px(down), 2);
  c.tolerance_px = std::max(options.k_sigma * std::sqrt(var), options.floor_px);
  c.moved = std::abs(c.radial_px) > c.tolerance_px || c.tangential_px < -c.tolerance_px;
  if (c.moved) c.shift_px = p - bottom;
  c.message = fmt::format(
      "still start {:.2f} px off the free swing's circle and {:.2f} px along it from its "
      "bottom (downwind > 0; tolerance {:.2f} px){}",
      c.radial_px, c.tangential_px, c.tolerance_px, c.moved ? ": the camera moved" : "");
  if (c.moved) {
    c.message += fmt::format("; this run's pivot is shifted by ({:+.2f}, {:+.2f}) px",
                             c.shift_px.x(), c.shift_px.y());
  }
  return c;
}

}  // namespace windbob::kinematics
