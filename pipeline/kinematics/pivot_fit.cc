#include "pipeline/kinematics/pivot_fit.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/core/median.h"
#include "pipeline/kinematics/dense_solve.h"

namespace windbob::kinematics {

namespace {
struct ArcResidual {
  ArcResidual(double x, double y, double inv_sigma) : x_(x), y_(y), inv_sigma_(inv_sigma) {}
  template <typename T>
  bool operator()(const T* c, const T* r, T* residual) const {
    const T dx = T(x_) - c[0], dy = T(y_) - c[1];
    residual[0] = (ceres::sqrt(dx * dx + dy * dy) - r[0]) * T(inv_sigma_);
    return true;
  }
  const double x_, y_, inv_sigma_;
};

struct RadiusPriorResidual {
  explicit RadiusPriorResidual(RadiusPrior p) : p_(p) {}
  template <typename T>
  bool operator()(const T* r, T* residual) const {
    residual[0] = (r[0] - T(p_.radius_px)) / T(p_.sigma_px);
    return true;
  }
  const RadiusPrior p_;
};

struct Solution {
  Eigen::Vector2d centre;
  double radius = 0;
  double cost = std::numeric_limits<double>::infinity();
  std::string report;
  bool usable = false;
};

Solution solve(const std::vector<Eigen::Vector2d>& points, const std::optional<RadiusPrior>& prior,
               double point_sigma_px, double huber_sigmas, Eigen::Vector2d centre, double radius,
               Eigen::Matrix3d* covariance) {
  double c[2] = {centre.x(), centre.y()};
  double r[1] = {radius};
  ceres::Problem problem;
  for (const auto& p : points)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ArcResidual, 1, 2, 1>(
                                 new ArcResidual(p.x(), p.y(), 1.0 / point_sigma_px)),
                             new ceres::HuberLoss(huber_sigmas), c, r);
  if (prior)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RadiusPriorResidual, 1, 1>(
                                 new RadiusPriorResidual(*prior)),
                             nullptr, r);
  const ceres::Solver::Summary summary = solve_dense(problem, 200);
  Solution s;
  s.centre = {c[0], c[1]};
  s.radius = r[0];
  s.cost = summary.final_cost;
  s.report = summary.BriefReport();
  s.usable = summary.IsSolutionUsable() && std::isfinite(c[0]) && std::isfinite(c[1]) && r[0] > 0;
  if (covariance && s.usable) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;  // reports a rank-deficient fit instead of failing
    co.null_space_rank = -1;
    ceres::Covariance cov(co);
    const std::vector<std::pair<const double*, const double*>> blocks = {{c, c}, {c, r}, {r, r}};
    if (cov.Compute(blocks, &problem)) {
      double cc[4], cr[2], rr[1];
      cov.GetCovarianceBlock(c, c, cc);
      cov.GetCovarianceBlock(c, r, cr);
      cov.GetCovarianceBlock(r, r, rr);
      *covariance << cc[0], cc[1], cr[0], cc[2], cc[3], cr[1], cr[0], cr[1], rr[0];
    } else {
      covariance->setConstant(std::numeric_limits<double>::infinity());
    }
  }
  return s;
}

}  // namespace

double PivotFit::pivot_sigma_x_px() const { return std::sqrt(pivot_cov_px2(0, 0)); }
double PivotFit::pivot_sigma_y_px() const { return std::sqrt(pivot_cov_px2(1, 1)); }
double PivotFit::pivot_sigma_max_px() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(pivot_cov_px2);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

double PivotFit::prior_tension_sigmas() const {
  if (!prior || !arc_radius_px || !arc_radius_sigma_px) return 0;
  return std::abs(*arc_radius_px - prior->radius_px) /
         std::hypot(*arc_radius_sigma_px, prior->sigma_px);
}

double PivotFit::radial_sigma_px(const Eigen::Vector2d& unit) const {
  // The circle's point along `unit` is c + R·unit; along `unit` it moves by
  // unit·δc + δR (a centre moved down with a radius shorter by as much leaves it).
  const Eigen::Vector3d j(unit.x(), unit.y(), 1);
  return std::sqrt(std::max(0.0, j.dot(cov * j)));
}

PivotFit fit_pivot(const std::vector<Eigen::Vector2d>& points,
                   const std::optional<RadiusPrior>& prior, const PivotFitOptions& options) {
  if (points.size() < 3) throw std::invalid_argument("fewer than 3 ball centres on the arc");
  if (prior && !(prior->radius_px > 0 && prior->sigma_px > 0))
    throw std::invalid_argument("the radius prior must be positive with a positive σ");

  // Starting points: the algebraic fit, and with a prior the two centres at the
  // prior's distance on either side of the points' principal line (a short arc's
  // algebraic fit can land anywhere, even on the wrong side).
  std::vector<std::pair<Eigen::Vector2d, double>> starts;
  const Eigen::Vector3d kasa = kasa_circle(points);
  if (kasa.allFinite() && kasa(2) > 0) starts.emplace_back(kasa.head<2>(), kasa(2));
  if (prior) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(scatter);
    const Eigen::Vector2d normal = es.eigenvectors().col(0);  // across the chord
    for (double side : {-1.0, 1.0})
      starts.emplace_back(mean + side * prior->radius_px * normal, prior->radius_px);
  }
  if (starts.empty()) throw std::invalid_argument("the ball centres lie on a line");

  // Pass 1 at unit scatter finds the circle; pass 2 weighs the points by their
  // robust scatter about it, so that the prior and the points weigh what they
  // are worth, and gives the covariance.
  auto best_of = [&](double sigma, const std::vector<std::pair<Eigen::Vector2d, double>>& from) {
    Solution best;
    for (const auto& [c, r] : from) {
      const Solution s = solve(points, prior, sigma, options.huber_sigmas, c, r, nullptr);
      if (s.usable && s.cost < best.cost) best = s;
    }
    if (!best.usable) throw std::invalid_argument("the circle fit did not converge");
    return best;
  };
  const Solution first = best_of(1.0, starts);
  std::vector<double> abs_residuals;
  for (const auto& p : points)
    abs_residuals.push_back(std::abs((p - first.centre).norm() - first.radius));
  const double point_sigma = std::max(1e-3, 1.4826 * median(abs_residuals));
  const double spans = std::min<double>(options.independent_spans, points.size());
  const double weight_sigma =
      std::sqrt(point_sigma * point_sigma +
                points.size() / spans * options.systematic_px * options.systematic_px);
  Eigen::Matrix3d cov;
  const Solution fit =
      solve(points, prior, weight_sigma, options.huber_sigmas * point_sigma / weight_sigma,
            first.centre, first.radius, &cov);
  if (!fit.usable) throw std::invalid_argument("the circle fit did not converge");

  PivotFit out;
  out.prior = prior;
  out.point_sigma_px = point_sigma;
  out.weight_sigma_px = weight_sigma;
  out.cov = cov;
  out.pivot_cov_px2 = cov.topLeftCorner<2, 2>();
  out.radius_sigma_px = std::sqrt(cov(2, 2));
  out.circle.centre_px = fit.centre;
  out.circle.radius_px = fit.radius;
  out.circle.n_points = static_cast<int>(points.size());
  out.circle.solver_report = fit.report;
  double ss = 0;
  for (const auto& p : points) ss += std::pow((p - fit.centre).norm() - fit.radius, 2);
  out.circle.rms_px = std::sqrt(ss / points.size());
  out.circle.arc_deg = arc_span_deg(points, fit.centre);

  if (prior) {
    Eigen::Matrix3d arc_cov;
    const Solution arc_only =
        solve(points, std::nullopt, weight_sigma, options.huber_sigmas * point_sigma / weight_sigma,
              fit.centre, fit.radius, &arc_cov);
    if (arc_only.usable && std::isfinite(arc_cov(2, 2)) &&
        std::sqrt(arc_cov(2, 2)) < options.max_sigma_fraction * fit.radius) {
      out.arc_radius_px = arc_only.radius;
      out.arc_radius_sigma_px = std::sqrt(arc_cov(2, 2));
    }
  }

  const double worst = out.pivot_sigma_max_px();
  if (!std::isfinite(worst) || worst > options.max_sigma_fraction * fit.radius) {
    throw std::invalid_argument(
        fmt::format("the arc spans {:.1f}° and leaves the pivot undetermined (σ {:.1f} px on a "
                    "radius of {:.0f} px){}",
                    out.circle.arc_deg, worst, fit.radius,
                    prior ? "" : " with no radius from the ball's apparent size"));
  }
  return out;
}

}  // namespace windbob::kinematics
