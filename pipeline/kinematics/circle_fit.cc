#include "pipeline/kinematics/circle_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pipeline/kinematics/dense_solve.h"

namespace windbob::kinematics {

namespace {
struct CircleResidual {
  CircleResidual(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* c, const T* r, T* residual) const {
    const T dx = T(x_) - c[0], dy = T(y_) - c[1];
    residual[0] = ceres::sqrt(dx * dx + dy * dy) - r[0];
    return true;
  }
  const double x_, y_;
};

}  // namespace

// Kåsa: x² + y² + D x + E y + F = 0 in linear least squares.
Eigen::Vector3d kasa_circle(const std::vector<Eigen::Vector2d>& p) {
  Eigen::MatrixXd a(p.size(), 3);
  Eigen::VectorXd b(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    a(i, 0) = p[i].x(), a(i, 1) = p[i].y(), a(i, 2) = 1;
    b(i) = -(p[i].squaredNorm());
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  const double cx = -def(0) / 2, cy = -def(1) / 2;
  return {cx, cy, std::sqrt(std::max(0.0, cx * cx + cy * cy - def(2)))};
}

double arc_span_deg(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& centre) {
  // Angles measured from the mean direction so the span never wraps.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += (p - centre).normalized();
  const double ref = std::atan2(mean.y(), mean.x());
  double lo = 1e9, hi = -1e9;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - centre;
    const double a = std::remainder(std::atan2(d.y(), d.x()) - ref, 2 * std::numbers::pi);
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  return (hi - lo) * 180 / std::numbers::pi;
}

CircleFit fit_circle(const std::vector<Eigen::Vector2d>& points, double huber_px,
                     double min_arc_deg) {
  if (points.size() < 3) throw std::invalid_argument("circle fit: fewer than 3 points");
  const Eigen::Vector3d init = kasa_circle(points);
  double c[2] = {init(0), init(1)};
  double r[1] = {init(2)};
  if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(r[0]))
    throw std::invalid_argument("circle fit: the points lie on a line");

  ceres::Problem problem;
  for (const auto& p : points)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CircleResidual, 1, 2, 1>(
                                 new CircleResidual(p.x(), p.y())),
                             new ceres::HuberLoss(huber_px), c, r);
  const ceres::Solver::Summary summary = solve_dense(problem);
  if (!summary.IsSolutionUsable())
    throw std::invalid_argument("circle fit failed: " + summary.BriefReport());

  CircleFit fit;
  fit.centre_px = {c[0], c[1]};
  fit.radius_px = r[0];
  fit.n_points = static_cast<int>(points.size());
  fit.solver_report = summary.BriefReport();
  double ss = 0;
  for (const auto& p : points) ss += std::pow((p - fit.centre_px).norm() - fit.radius_px, 2);
  fit.rms_px = std::sqrt(ss / points.size());
  fit.arc_deg = arc_span_deg(points, fit.centre_px);
  if (fit.arc_deg < min_arc_deg)
    throw std::invalid_argument("circle fit: the arc spans only " + std::to_string(fit.arc_deg) +
                                "°, too narrow to locate the pivot (need " +
                                std::to_string(min_arc_deg) + "°)");
  return fit;
}

}  // namespace windbob::kinematics
