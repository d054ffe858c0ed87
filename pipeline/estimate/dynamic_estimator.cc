#include "pipeline/estimate/dynamic_estimator.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "pipeline/estimate/planar_partials.h"
#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"

namespace windbob::estimate {
namespace {

// r = θ̈_measured − f(θ, θ̇, W), through the model's own templated equation.
struct PlanarAccelerationResidual {
  PlanarAccelerationResidual(const model::ParamsD& P, double theta, double theta_dot,
                             double theta_ddot)
      : P_(P), theta_(theta), theta_dot_(theta_dot), theta_ddot_(theta_ddot) {}

  template <typename T>
  bool operator()(const T* wind, T* residual) const {
    const model::Params<T> P = P_.cast<T>();
    residual[0] = T(theta_ddot_) - model::planar_theta_ddot(P, T(theta_), T(theta_dot_), wind[0]);
    return true;
  }

  model::ParamsD P_;
  double theta_, theta_dot_, theta_ddot_;
};

bool usable(const AngleHistory& h, std::size_t k) {
  return std::isfinite(h.theta_rad[k]) && std::isfinite(h.theta_dot_rad_s[k]) &&
         std::isfinite(h.theta_ddot_rad_s2[k]);
}

}  // namespace

WindSeries estimate_dynamic(const model::ParamsD& P, const AngleHistory& h,
                            const DynamicOptions& o) {
  h.validate(true);
  double noise = o.acceleration_noise_rad_s2;
  if (!(noise > 0)) noise = still_theta_ddot_noise_rad_s2(h, o.still_duration_s);
  // Without a still start, the run's typical residual stands in (below).
  const bool noise_known = std::isfinite(noise);
  noise = std::max(noise_known ? noise : 0.0, o.min_acceleration_noise_rad_s2);
  std::vector<double> sum_j2_of(h.size(), 0.0);

  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 100;
  solver.function_tolerance = 1e-16;
  solver.gradient_tolerance = 1e-20;
  solver.parameter_tolerance = 1e-14;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;

  const std::size_t n = h.size();
  const std::size_t half = static_cast<std::size_t>(std::max(o.window_half_width, 0));
  WindSeries out = WindSeries::empty_like(h, "dynamic");
  for (std::size_t k = 0; k < n; ++k) {
    if (!usable(h, k)) continue;
    const std::size_t lo = k >= half ? k - half : 0, hi = std::min(n - 1, k + half);
    double wind = 0;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    double mean_theta = 0;
    int count = 0;
    for (std::size_t j = lo; j <= hi; ++j) {
      if (!usable(h, j)) continue;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PlanarAccelerationResidual, 1, 1>(
                                   new PlanarAccelerationResidual(P, h.theta_rad[j],
                                                                  h.theta_dot_rad_s[j],
                                                                  h.theta_ddot_rad_s2[j])),
                               nullptr, &wind);
      mean_theta += h.theta_rad[j];
      ++count;
    }
    // Start from the equilibrium reading, kept off W = 0 where ∂f/∂W vanishes.
    mean_theta /= count;
    wind = model::wind_from_equilibrium_m_s(P, mean_theta);
    if (std::abs(wind) < 0.5) wind = mean_theta < 0 ? -0.5 : 0.5;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);

    double sum_r2 = 0, sum_j2 = 0;
    for (std::size_t j = lo; j <= hi; ++j) {
      if (!usable(h, j)) continue;
      const PlanarPartials d = planar_partials(P, h.theta_rad[j], h.theta_dot_rad_s[j], wind);
      const double r = h.theta_ddot_rad_s2[j] - d.theta_ddot_rad_s2;
      sum_r2 += r * r;
      sum_j2 += d.d_wind * d.d_wind;
    }
    const double rms = std::sqrt(sum_r2 / count);
    const bool ok = summary.IsSolutionUsable() && std::isfinite(wind);
    out.wind_m_s[k] = ok ? wind : std::nan("");
    out.sigma_m_s[k] = ok && sum_j2 > 0 ? noise / std::sqrt(sum_j2) : std::nan("");
    sum_j2_of[k] = sum_j2;
    out.residual[k] = rms;
    out.outlier[k] = !ok;
  }
  // Outliers against the larger of the θ̈ noise and the run's typical residual
  // (its median), so that noise the still start does not show (in θ or θ̇)
  // does not flag every frame.
  std::vector<double> residuals;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(out.residual[k])) residuals.push_back(out.residual[k]);
  double typical = 0;
  if (!residuals.empty()) {
    auto mid = residuals.begin() + static_cast<long>(residuals.size() / 2);
    std::nth_element(residuals.begin(), mid, residuals.end());
    typical = *mid;
  }
  if (!noise_known && typical > noise) {
    // The window RMS of white noise is ≈ σ·sqrt((n − 1)/n): undo that.
    const double m = 2.0 * static_cast<double>(half) + 1;
    noise = m > 1 ? typical * std::sqrt(m / (m - 1)) : typical;
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(out.wind_m_s[k]) && sum_j2_of[k] > 0)
        out.sigma_m_s[k] = noise / std::sqrt(sum_j2_of[k]);
  }
  const double threshold = o.outlier_factor * std::max(noise, typical);
  for (std::size_t k = 0; k < n; ++k)
    if (out.residual[k] > threshold) out.outlier[k] = 1;
  return out;
}

}  // namespace windbob::estimate
