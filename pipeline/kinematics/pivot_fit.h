#pragma once
// The pivot and the image scale together: the circle the ball's centre traces
// about the pivot has radius L·(pixels per metre), and the ball's apparent size
// gives the pixels per metre (its known diameter). With that radius as a prior,
// a short arc (a ±10° swing filmed with the pivot above the frame) fixes the
// centre; a wide arc fixes it alone and the prior only confirms it.
//
// Weighted least squares with Ceres: the geometric residuals |p − c| − R in units
// of the points' scatter (Huber beyond 3σ against stray detections) and, when
// given, (R − R_prior)/σ_prior. The pivot's covariance comes from the fit
// (ceres::Covariance), with each point's σ raised for the tracker's systematic,
// position-dependent error (PivotFitOptions).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/kinematics/circle_fit.h"

namespace windbob::kinematics {

struct RadiusPrior {
  double radius_px = 0;  // L · pixels per metre
  double sigma_px = 0;   // 1σ
};

struct PivotFit {
  CircleFit circle;  // centre, radius, RMS, arc span, points
  Eigen::Matrix2d pivot_cov_px2 = Eigen::Matrix2d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // of (centre x, centre y, radius), px²
  double radius_sigma_px = 0;
  double point_sigma_px = 0;   // robust scatter of the points about the circle
  double weight_sigma_px = 0;  // σ each point was weighted with (scatter and systematic)
  std::optional<RadiusPrior> prior;
  // With a prior, the arc's own radius (fitted without it), when the arc fixes
  // one: far from the prior, the ball's size or L is wrong, or the track's
  // shape is (prior_tension_sigmas()).
  std::optional<double> arc_radius_px, arc_radius_sigma_px;
  double prior_tension_sigmas() const;  // |arc − prior| / combined σ; 0 without both
  double pivot_sigma_x_px() const;
  double pivot_sigma_y_px() const;
  double pivot_sigma_max_px() const;  // along the worst direction
  // 1σ of the circle's distance from the pivot along the direction `unit`:
  // small where the arc was measured, whatever the pivot's own σ (they correlate).
  double radial_sigma_px(const Eigen::Vector2d& unit) const;
};

struct PivotFitOptions {
  double huber_sigmas = 3;
  // Undetermined when the pivot's σ along its worst direction exceeds this
  // fraction of the radius (a free fit of a few degrees of arc).
  double max_sigma_fraction = 0.10;
  // The tracker's errors depend on where the ball is (the background behind it,
  // its blur), so they do not average out along the arc: the arc's shape is
  // known only to about this much, as if it held `independent_spans` points.
  double systematic_px = 0.2;
  int independent_spans = 10;
};

// Throws std::invalid_argument when the pivot is undetermined; the
// message says what is missing, the caller says which manifest key settles it.
PivotFit fit_pivot(const std::vector<Eigen::Vector2d>& points_px,
                   const std::optional<RadiusPrior>& prior, const PivotFitOptions& options = {});

}  // namespace windbob::kinematics
