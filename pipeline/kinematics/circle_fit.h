#pragma once
// The pivot as the centre of the circle the ball's centre traces in the image
// (geometric fit with Ceres, Huber loss against stray detections, started from
// the algebraic Kåsa fit). Needs a wide arc: the free swing's.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace windbob::kinematics {

struct CircleFit {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double radius_px = 0;
  double rms_px = 0;   // of the geometric residuals |p − c| − R
  double arc_deg = 0;  // angular span of the points about the centre
  int n_points = 0;
  std::string solver_report;  // Ceres BriefReport
};

// Kåsa's algebraic fit (centre x, y and radius); NaN when the points lie on a line.
Eigen::Vector3d kasa_circle(const std::vector<Eigen::Vector2d>& points_px);
// Angular span of the points about a centre, in degrees (never wraps).
double arc_span_deg(const std::vector<Eigen::Vector2d>& points_px,
                    const Eigen::Vector2d& centre_px);

// Throws std::invalid_argument for fewer than 3 points or an arc too narrow to
// locate a centre (min_arc_deg).
CircleFit fit_circle(const std::vector<Eigen::Vector2d>& points_px, double huber_px = 1.0,
                     double min_arc_deg = 20.0);

}  // namespace windbob::kinematics
