#include "pipeline/estimate/calibration_line.h"

#include <Eigen/Dense>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace windbob::estimate {

CalibrationLine fit_calibration_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("calibration: throttles and winds differ in number");
  if (std::set<double>(x.begin(), x.end()).size() < 2)
    throw std::invalid_argument("calibration needs wind runs at two or more throttles, got " +
                                std::to_string(x.size()) + " run(s)");
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1;
    A(i, 1) = x[static_cast<std::size_t>(i)];
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector2d beta = A.colPivHouseholderQr().solve(b);
  const double rss = (A * beta - b).squaredNorm();
  CalibrationLine line;
  line.n = x.size();
  line.intercept_m_s = beta(0);
  line.slope_m_s_per_pct = beta(1);
  line.residual_rms_m_s = std::sqrt(rss / static_cast<double>(n));
  if (n > 2) {
    const Eigen::Matrix2d cov = rss / static_cast<double>(n - 2) * (A.transpose() * A).inverse();
    line.intercept_sigma_m_s = std::sqrt(cov(0, 0));
    line.slope_sigma_m_s_per_pct = std::sqrt(cov(1, 1));
    line.slope_intercept_correlation = cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1));
  }
  return line;
}

}  // namespace windbob::estimate
