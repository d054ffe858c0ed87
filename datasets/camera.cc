#include "datasets/camera.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace windbob::synth {

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& p_m) const {
  if (distortion.is_zero()) return project_ideal(p_m);
  const Eigen::Vector3d c = to_camera(p_m);
  return principal_px + focal_px * distortion.distort({c.x() / c.z(), c.y() / c.z()});
}

Eigen::Vector2d PinholeCamera::project_ideal(const Eigen::Vector3d& p_m) const {
  const Eigen::Vector3d c = to_camera(p_m);
  return principal_px + focal_px * Eigen::Vector2d(c.x() / c.z(), c.y() / c.z());
}

double PinholeCamera::drawn_radius_px(const Eigen::Vector3d& p_m, double radius_m) const {
  const double r = sphere_radius_px(p_m, radius_m);
  if (distortion.is_zero()) return r;
  const Eigen::Vector3d c = to_camera(p_m);
  return r * std::sqrt(std::abs(distortion.jacobian({c.x() / c.z(), c.y() / c.z()}).determinant()));
}

Eigen::Matrix3d PinholeCamera::camera_matrix() const {
  Eigen::Matrix3d k;
  k << focal_px, 0, principal_px.x(), 0, focal_px, principal_px.y(), 0, 0, 1;
  return k;
}

double PinholeCamera::sphere_radius_px(const Eigen::Vector3d& p_m, double radius_m) const {
  const double dist = (p_m - centre_m).norm();
  return focal_px * radius_m / std::sqrt(dist * dist - radius_m * radius_m);
}

double PinholeCamera::pixels_per_m_at_swing_plane() const {
  // Distance from the camera centre to the plane y = 0 along the optical axis.
  const Eigen::Vector3d axis = world_to_camera.row(2).transpose();
  return focal_px * std::abs(axis.y()) / std::abs(centre_m.y());
}

Eigen::Matrix<double, 2, 3> PinholeCamera::roll_affine() const {
  const double a = roll_deg * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix<double, 2, 3> m;
  const double cx = principal_px.x(), cy = principal_px.y();
  m << c, -s, cx - c * cx + s * cy, s, c, cy - s * cx - c * cy;
  return m;
}

nlohmann::json PinholeCamera::to_json() const {
  nlohmann::json r = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    r.push_back({world_to_camera(i, 0), world_to_camera(i, 1), world_to_camera(i, 2)});
  nlohmann::json j = {
      {"model", distortion.is_zero()
                    ? "pinhole, no distortion"
                    : "pinhole with Brown-Conrady distortion (OpenCV's convention)"},
      {"camera_matrix",
       {{focal_px, 0, principal_px.x()}, {0, focal_px, principal_px.y()}, {0, 0, 1}}},
      {"distortion", lens_distortion_to_json(distortion)},
      {"width_px", width_px},
      {"height_px", height_px},
      {"focal_px", focal_px},
      {"principal_px", {principal_px.x(), principal_px.y()}},
      {"centre_m", {centre_m.x(), centre_m.y(), centre_m.z()}},
      {"world_to_camera", r},
      {"roll_deg", roll_deg},
      {"pixels_per_m", pixels_per_m_at_swing_plane()}};
  // Only an oblique camera names its orbit (a square one's truth is unchanged).
  if (pan_deg != 0 || tilt_deg != 0) {
    j["pan_deg"] = pan_deg;
    j["tilt_deg"] = tilt_deg;
  }
  return j;
}

CameraFraming framing_from_json(const JsonReader& in) {
  in.require_object();
  for (const auto& [key, value] : in.node().items())
    if (key != "distance_m" && key != "pivot_row_px")
      in.fail(key, "unknown key (expected distance_m or pivot_row_px)");
  CameraFraming f;
  f.distance_m = in.positive_or("distance_m", f.distance_m);
  f.pivot_row_px = in.number_or("pivot_row_px", f.pivot_row_px);
  return f;
}

nlohmann::json framing_to_json(const CameraFraming& f) {
  return {{"distance_m", f.distance_m}, {"pivot_row_px", f.pivot_row_px}};
}

Eigen::Matrix3d camera_orbit(double pan_deg, double tilt_deg) {
  const double p = pan_deg * std::numbers::pi / 180.0, t = tilt_deg * std::numbers::pi / 180.0;
  Eigen::Matrix3d pan, tilt;
  pan << std::cos(p), -std::sin(p), 0, std::sin(p), std::cos(p), 0, 0, 0, 1;
  tilt << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
  return tilt * pan;
}

PinholeCamera make_campaign_camera(int width_px, int height_px, double roll_deg,
                                   const CameraFraming& framing, double pan_deg, double tilt_deg) {
  PinholeCamera cam;
  const double s = width_px / 1920.0;
  cam.width_px = width_px;
  cam.height_px = height_px;
  cam.focal_px = 1664.0 * s;
  cam.principal_px = {width_px / 2.0, height_px / 2.0};
  const double distance_m = framing.distance_m;
  const double pivot_v_px = framing.pivot_row_px * s;
  // v = c_y + f (z_c − z)/d for a point of the swing plane at height z.
  const double zc = (pivot_v_px - cam.principal_px.y()) * distance_m / cam.focal_px;
  cam.centre_m = {0.0, -distance_m, zc};
  Eigen::Matrix3d unrolled;
  unrolled << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const double a = roll_deg * std::numbers::pi / 180.0;
  Eigen::Matrix3d roll;
  roll << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  cam.world_to_camera = roll * unrolled;
  cam.roll_deg = roll_deg;
  if (pan_deg != 0 || tilt_deg != 0) {
    // Orbit about the pivot: world_to_camera · (p − c) becomes
    // world_to_camera · (O p − c) = (world_to_camera O) (p − Oᵀ c).
    const Eigen::Matrix3d orbit = camera_orbit(pan_deg, tilt_deg);
    cam.centre_m = orbit.transpose() * cam.centre_m;
    cam.world_to_camera = cam.world_to_camera * orbit;
    cam.pan_deg = pan_deg;
    cam.tilt_deg = tilt_deg;
  }
  return cam;
}

}  // namespace windbob::synth
