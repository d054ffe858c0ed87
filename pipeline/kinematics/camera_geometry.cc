#include "pipeline/kinematics/camera_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/core/median.h"
#include "pipeline/core/units.h"

namespace windbob::kinematics {

namespace {

Eigen::Vector2d direction(double angle_from_image_down) {
  // Image down is (0, 1); positive angles turn towards +x.
  return {std::sin(angle_from_image_down), std::cos(angle_from_image_down)};
}

// Centre of a free swing's oscillation, as an angle from image down: the
// median of the midpoints of successive turning points.
std::optional<double> oscillation_centre(const RunTrack& run, const Eigen::Vector2d& pivot) {
  std::vector<double> a;
  for (const auto& s : run.samples)
    if (s.seen) a.push_back(image_angle_rad(pivot, {0, 1}, {s.x_px, s.y_px}));
  struct Extreme {
    double angle;
    bool is_max;
  };
  std::vector<Extreme> extremes;
  // A turning point: the strict extreme of its ±3-sample neighbourhood.
  const int w = 3;
  for (int k = w; k + w < static_cast<int>(a.size()); ++k) {
    bool is_max = true, is_min = true;
    for (int j = k - w; j <= k + w; ++j) {
      if (j == k) continue;
      is_max = is_max && a[k] > a[j];
      is_min = is_min && a[k] < a[j];
    }
    if (!is_max && !is_min) continue;
    // Vertex of the parabola through the three samples about the extreme: the
    // sampled peak misses the true one by up to θ̈ (Δt/2)² / 2.
    const double curvature = a[k - 1] - 2 * a[k] + a[k + 1];
    const double vertex = a[k] - std::pow(a[k + 1] - a[k - 1], 2) / (8 * curvature);
    extremes.push_back({curvature != 0 ? vertex : a[k], is_max});
  }
  // Centre from each three successive alternating extremes x0, x1, x2 by
  // Aitken's Δ²: exact when the swing decays geometrically about the centre
  // c, (x1 − c)² = (x0 − c)(x2 − c); simple midpoints would be biased by the decay.
  std::vector<double> mids;
  for (size_t i = 2; i < extremes.size(); ++i) {
    const Extreme &e0 = extremes[i - 2], &e1 = extremes[i - 1], &e2 = extremes[i];
    if (e0.is_max == e1.is_max || e1.is_max == e2.is_max) continue;
    if (std::abs(e1.angle - e0.angle) < 2 * kRadPerDeg ||
        std::abs(e2.angle - e1.angle) < 2 * kRadPerDeg)
      continue;
    const double x0 = e0.angle, x1 = e1.angle, x2 = e2.angle;
    mids.push_back((x0 * x2 - x1 * x1) / (x0 + x2 - 2 * x1));
  }
  if (mids.size() < 2) return std::nullopt;
  return median(mids);
}

// The free swing's centres for the pivot's circle fit: those of the slowest
// third of the swinging frames (a ball held before release adds nothing to the
// arc). A ball moving fast is a blur streak whose centre the tracker places
// slightly inside the arc (tens of px per frame at the bottom); near the
// turning points it is sharp, and those points span the widest arc anyway.
// Falls back to every centre when too few slow ones remain. A swing narrower
// than kNarrowSwingDeg is slow everywhere (its blur is a fraction of a pixel)
// and keeps every centre: its slowest third is two clusters at the turning
// points, whose shape says little about the radius.
constexpr double kNarrowSwingDeg = 45;
std::vector<Eigen::Vector2d> arc_points(const RunTrack& run) {
  std::vector<Eigen::Vector2d> all, slow;
  std::vector<double> speed;
  const auto& s = run.samples;
  for (size_t k = 0; k < s.size(); ++k) {
    if (!s[k].seen) continue;
    all.emplace_back(s[k].x_px, s[k].y_px);
    if (k == 0 || k + 1 == s.size() || !s[k - 1].seen || !s[k + 1].seen) {
      speed.push_back(NAN);
      continue;
    }
    speed.push_back(0.5 * std::hypot(s[k + 1].x_px - s[k - 1].x_px, s[k + 1].y_px - s[k - 1].y_px));
  }
  std::vector<double> moving;
  for (double v : speed)
    if (std::isfinite(v) && v > 0.5) moving.push_back(v);
  if (moving.size() < 60) return all;
  const Eigen::Vector3d kasa = kasa_circle(all);
  if (kasa.allFinite() && arc_span_deg(all, kasa.head<2>()) < kNarrowSwingDeg) return all;
  const auto third = moving.begin() + static_cast<long>(moving.size() / 3);
  std::nth_element(moving.begin(), third, moving.end());
  const double threshold = *third;
  for (size_t i = 0; i < all.size(); ++i)
    if (std::isfinite(speed[i]) && speed[i] > 0.5 && speed[i] <= threshold) slow.push_back(all[i]);
  return slow.size() >= 20 ? slow : all;
}
}  // namespace

double image_angle_rad(const Eigen::Vector2d& pivot, const Eigen::Vector2d& down,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - pivot;
  const Eigen::Vector2d side(down.y(), -down.x());
  return std::atan2(d.dot(side), d.dot(down));
}

std::optional<RadiusPrior> radius_prior(const RunTrack& run, const CameraSettings& settings) {
  if (!(settings.ball_radius_m > 0) || !(settings.length_m > 0)) return std::nullopt;
  std::vector<double> radii;
  for (const auto& s : run.samples)
    if (s.seen && s.radius_px > 0) radii.push_back(s.radius_px);
  if (radii.size() < 10) return std::nullopt;
  const double r_px = median(radii);
  std::vector<double> dev;
  for (double r : radii) dev.push_back(std::abs(r - r_px));
  // σ of a median: 1.2533 σ/√n, σ from the MAD.
  const double median_sigma_px = 1.2533 * 1.4826 * median(dev) / std::sqrt(radii.size());
  const double rel_r = std::hypot(median_sigma_px, settings.radius_bias_px) / r_px;
  const double rel_d = settings.ball_radius_sigma_m / settings.ball_radius_m;
  const double rel_l = settings.length_sigma_m / settings.length_m;
  RadiusPrior p;
  p.radius_px = settings.length_m * r_px / settings.ball_radius_m;
  p.sigma_px = p.radius_px * std::sqrt(rel_r * rel_r + rel_d * rel_d + rel_l * rel_l);
  return p;
}

CameraGeometry camera_geometry(const std::vector<RunTrack>& runs, const CameraSettings& settings) {
  CameraGeometry g;
  // Pivot.
  if (settings.pivot_px) {
    g.pivot_px = *settings.pivot_px;
    g.pivot_source = "manifest";
  } else {
    std::vector<Eigen::Vector2d> pts;
    std::optional<RadiusPrior> prior;
    for (const auto& r : runs)
      if (r.kind == "free_swing") {
        for (const auto& p : arc_points(r)) pts.push_back(p);
        if (!prior) prior = radius_prior(r, settings);
      }
    if (pts.empty())
      throw std::invalid_argument(
          "no pivot: the manifest gives no camera.pivot_px and no free swing run has been tracked "
          "(its arc is what locates the pivot)");
    try {
      g.pivot_fit = fit_pivot(pts, prior);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(
          std::string("pivot from the free swing's arc: ") + e.what() +
          (prior ? "; give camera.pivot_px in the manifest, or film a wider swing"
                 : "; give camera.pivot_px in the manifest, or apparatus.ball_diameter_m (with "
                   "string_length_m) so that the ball's apparent size fixes the arc's radius"));
    }
    g.pivot_px = g.pivot_fit->circle.centre_px;
    g.pivot_source = "fit";
  }

  // Vertical: median direction and length of the wind runs' still starts.
  std::vector<double> angles, lengths;
  for (const auto& r : runs) {
    if (r.kind != "wind") continue;
    if (const auto still = find_still_start(r.samples, settings.still)) {
      const Eigen::Vector2d p(still->x_px, still->y_px);
      angles.push_back(image_angle_rad(g.pivot_px, {0, 1}, p));
      lengths.push_back((p - g.pivot_px).norm());
    }
  }
  if (!angles.empty()) {
    g.rest_px = g.pivot_px + median(lengths) * direction(median(angles));
    g.vertical_source = "wind_still_starts";
  } else {
    std::optional<double> centre;
    double length = 0;
    for (const auto& r : runs) {
      if (r.kind != "free_swing" || centre) continue;
      centre = oscillation_centre(r, g.pivot_px);
      std::vector<double> l;
      for (const auto& s : r.samples)
        if (s.seen) l.push_back((Eigen::Vector2d(s.x_px, s.y_px) - g.pivot_px).norm());
      if (!l.empty()) length = median(l);
    }
    if (!centre)
      throw std::invalid_argument(
          "no vertical: no wind run starts still and no free swing oscillates visibly");
    g.rest_px = g.pivot_px + length * direction(*centre);
    g.vertical_source = "free_swing_centre";
  }

  // The free swing's own circle and bottom, against which each wind run's still
  // start is checked (camera_shift.h).
  for (const auto& r : runs) {
    if (r.kind != "free_swing") continue;
    std::vector<double> l;
    for (const auto& s : r.samples)
      if (s.seen) l.push_back((Eigen::Vector2d(s.x_px, s.y_px) - g.pivot_px).norm());
    if (l.empty()) continue;
    g.free_swing_radius_px = g.pivot_fit ? g.pivot_fit->circle.radius_px : median(l);
    if (const auto centre = oscillation_centre(r, g.pivot_px))
      g.free_swing_rest_px = g.pivot_px + g.free_swing_radius_px * direction(*centre);
    break;
  }

  // Downwind: the wind runs' mean deflection from their rest.
  if (settings.downwind_sign) {
    g.downwind_sign = *settings.downwind_sign >= 0 ? 1 : -1;
    g.downwind_source = "manifest";
  } else {
    double sum = 0;
    int n = 0;
    const Eigen::Vector2d down = g.down();
    for (const auto& r : runs) {
      if (r.kind != "wind") continue;
      for (const auto& s : r.samples)
        if (s.seen) sum += image_angle_rad(g.pivot_px, down, {s.x_px, s.y_px}), ++n;
    }
    if (n > 0 && std::abs(sum / n) > 0.05 * kRadPerDeg) {
      g.downwind_sign = sum > 0 ? 1 : -1;
      g.downwind_source = "wind_deflection";
    } else {
      g.downwind_sign = 1;
      g.downwind_source = "default";
    }
  }

  // Pose: the free swing's centres lie on a circle of radius L in its plane.
  if (settings.intrinsics) {
    PoseFitInput in;
    in.intrinsics = *settings.intrinsics;
    in.pivot_px = g.pivot_px;
    in.down = g.down();
    in.downwind_sign = g.downwind_sign;
    in.length_m = settings.length_m;
    in.initial_depth_m =
        settings.intrinsics->focal_px * settings.length_m / (g.rest_px - g.pivot_px).norm();
    for (const auto& r : runs)
      if (r.kind == "free_swing")
        for (const auto& s : r.samples)
          if (s.seen) in.centres_px.emplace_back(s.x_px, s.y_px);
    if (in.centres_px.empty()) {
      g.pose_note = "no tracked free swing: the camera is taken to look square at the swing plane";
    } else {
      try {
        g.pose = fit_camera_pose(in);
      } catch (const std::invalid_argument& e) {
        g.pose_note =
            std::string(e.what()) + ": the camera is taken to look square at the swing plane";
      }
    }
  }
  return g;
}

}  // namespace windbob::kinematics
