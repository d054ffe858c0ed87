#pragma once
// The synthetic webcam: an ideal pinhole (no lens distortion) looking along +y at
// the swing plane (the x–z plane through the pivot), image x along world x
// (downwind to the right), image y along −z. It may be rolled about its optical
// axis. A ball nearer the camera (y < 0) looks bigger, as on film.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace windbob::synth {

// A sphere's outline in a pinhole image: the cone of rays tangent to it cut by
// the image plane, an ellipse elongated along the line from the principal
// point, whose centre lies farther out than the projection of the sphere's
// centre (by f tanα r² / (z² − r²), α the centre's angle off the optical axis
// and z its depth).
struct SphereOutline {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();    // the ellipse's centre
  Eigen::Vector2d major_axis = Eigen::Vector2d::UnitX();  // unit; radial from the principal point
  double semi_major_px = 0, semi_minor_px = 0;
  // [u v 1] conic [u v 1]ᵀ: 0 on the outline, < 0 inside.
  Eigen::Matrix3d conic = Eigen::Matrix3d::Zero();
};

struct PinholeCamera {
  int width_px = 1920, height_px = 1080;
  double focal_px = 1664;              // ≈ 60° horizontal field of view
  Eigen::Vector2d principal_px{960, 540};
  Eigen::Vector3d centre_m{0, -1.28, -0.345};  // camera centre in the pivot frame
  Eigen::Matrix3d world_to_camera;     // rows: camera x (right), y (down), z (forward)
  double roll_deg = 0;

  // Camera coordinates of a world point (z_cam > 0 in front).
  Eigen::Vector3d to_camera(const Eigen::Vector3d& p_m) const {
    return world_to_camera * (p_m - centre_m);
  }
  Eigen::Vector2d project(const Eigen::Vector3d& p_m) const;
  // Apparent radius of a sphere of radius r centred at p: f·tan(asin(r/dist)),
  // its outline's radius on the optical axis. Off the axis the outline is
  // sphere_outline_px's ellipse: semi-axes larger by about 1/cosα (minor) and
  // 1/cos²α (major), centre up to 0.25 px from the projected centre at the
  // frame's edge at 1080p.
  double sphere_radius_px(const Eigen::Vector3d& p_m, double radius_m) const;
  // The sphere's exact outline (the sphere wholly in front of the camera).
  SphereOutline sphere_outline_px(const Eigen::Vector3d& p_m, double radius_m) const;
  // Pixels per metre in the swing plane along the optical axis: f / distance.
  double pixels_per_m_at_swing_plane() const;
  // Rotation of the image about the principal point by the roll (the map from an
  // unrolled image to this camera's image).
  Eigen::Matrix<double, 2, 3> roll_affine() const;

  nlohmann::json to_json() const;
};

// The campaign's camera at a scale (1 → 1920×1080): distance 1.28 m from the
// swing plane, horizontal optical axis below the pivot so that the pivot sits at
// (960, 92)·scale and the ball at rest near (960, 872)·scale before any roll.
PinholeCamera make_campaign_camera(int width_px, int height_px, double roll_deg);

}  // namespace windbob::synth
