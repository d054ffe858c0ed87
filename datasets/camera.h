#pragma once
// The synthetic webcam: a pinhole with optional Brown–Conrady lens distortion
// (lens_distortion.h; none by default) looking along +y at the swing plane (the
// x–z plane through the pivot), image x along world x (downwind to the right),
// image y along −z. It may be rolled about its optical axis. A ball nearer the
// camera (y < 0) looks bigger, as on film.
//
// It may also look at the swing plane obliquely: the camera orbits the pivot,
// first by pan_deg about the vertical (z), then by tilt_deg about the
// horizontal x axis, so the pivot keeps its pixel. In camera coordinates a
// world point p is seen as the square camera would see pose · p, with
//   pose = R_x(tilt) R_z(pan)   (R_a(α): the right-handed rotation by α about a)
// so pan > 0 brings the downwind side (+x) nearer the far side (+y), and
// tilt > 0 lifts the far side (+y) upwards — the camera then looks down on the
// ball's rest from above the pivot's height.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "datasets/lens_distortion.h"
#include "pipeline/core/json_reader.h"

namespace windbob::synth {

struct PinholeCamera {
  int width_px = 1920, height_px = 1080;
  double focal_px = 1664;  // ≈ 60° horizontal field of view
  Eigen::Vector2d principal_px{960, 540};
  Eigen::Vector3d centre_m{0, -1.28, -0.345};  // camera centre in the pivot frame
  Eigen::Matrix3d world_to_camera;             // rows: camera x (right), y (down), z (forward)
  double roll_deg = 0;
  double pan_deg = 0, tilt_deg = 0;  // the orbit about the pivot (above)
  LensDistortion distortion;         // zero: an ideal pinhole

  // Camera coordinates of a world point (z_cam > 0 in front).
  Eigen::Vector3d to_camera(const Eigen::Vector3d& p_m) const {
    return world_to_camera * (p_m - centre_m);
  }
  // The pixel a world point is imaged at, through the lens.
  Eigen::Vector2d project(const Eigen::Vector3d& p_m) const;
  // The same without the lens: the ideal pinhole pixel.
  Eigen::Vector2d project_ideal(const Eigen::Vector3d& p_m) const;
  // Apparent radius of a sphere of radius r centred at p: f·tan(asin(r/dist)),
  // the disc the ball is drawn as (the exact perspective outline is an ellipse
  // whose centre differs from the projected centre by < 0.25 px at the frame's
  // edge at 1080p; the generator draws and reports the projected centre).
  double sphere_radius_px(const Eigen::Vector3d& p_m, double radius_m) const;
  // The radius of the disc drawn for that sphere through the lens: the pinhole
  // radius times √det J of the lens map at the centre, the disc of the same
  // area. The lens also stretches the disc into an oval and moves its centroid
  // off the distorted centre by the map's curvature; both are second order in
  // the ball's size: at 640×360 with k1 = −0.3, k2 = 0.1, p = 1e-3 the centroid
  // of the exactly distorted outline is within 0.05 px of the distorted centre
  // anywhere in the frame (synth_test, DistortedDisc). Without distortion this
  // is sphere_radius_px exactly.
  double drawn_radius_px(const Eigen::Vector3d& p_m, double radius_m) const;
  // OpenCV's camera matrix K = [f 0 cx; 0 f cy; 0 0 1].
  Eigen::Matrix3d camera_matrix() const;
  // Pixels per metre in the swing plane along the optical axis: f / distance.
  double pixels_per_m_at_swing_plane() const;
  // Rotation of the image about the principal point by the roll (the map from an
  // unrolled image to this camera's image).
  Eigen::Matrix<double, 2, 3> roll_affine() const;

  nlohmann::json to_json() const;
};

// Where the camera stands: its distance from the swing plane, and the image row
// of the pivot at 1920×1080 (scaled with the resolution; negative: above the
// frame, as when a long pendulum is filmed from close enough to see the ball).
struct CameraFraming {
  double distance_m = 1.28;
  double pivot_row_px = 92;
};
CameraFraming framing_from_json(const JsonReader& in);  // keys distance_m, pivot_row_px
nlohmann::json framing_to_json(const CameraFraming& framing);

// The campaign's camera at a scale (1 → 1920×1080): by default 1.28 m from the
// swing plane, horizontal optical axis below the pivot so that the pivot sits at
// (960, 92)·scale and the ball at rest near (960, 872)·scale before any roll.
// pan_deg and tilt_deg orbit that camera about the pivot (see PinholeCamera).
PinholeCamera make_campaign_camera(int width_px, int height_px, double roll_deg,
                                   const CameraFraming& framing = {}, double pan_deg = 0,
                                   double tilt_deg = 0);
// The orbit's rotation R_x(tilt) R_z(pan) (identity for 0, 0).
Eigen::Matrix3d camera_orbit(double pan_deg, double tilt_deg);

}  // namespace windbob::synth
