#include "web/bindings/window_dynamic.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/median.h"
#include "pipeline/estimate/planar_partials.h"
#include "pipeline/model/derived.h"

namespace windbob::web {

estimate::WindSeries estimate_dynamic_gauss_newton(const model::ParamsD& P,
                                                   const estimate::AngleHistory& h,
                                                   int half_width) {
  h.validate(true);
  estimate::WindSeries out = estimate::WindSeries::empty_like(h, "dynamic");
  const long n = static_cast<long>(h.size());
  std::vector<double> grad_norm(h.size(), std::nan(""));
  auto usable = [&](long j) {
    return std::isfinite(h.theta_rad[j]) && std::isfinite(h.theta_dot_rad_s[j]) &&
           std::isfinite(h.theta_ddot_rad_s2[j]);
  };
  for (long k = 0; k < n; ++k) {
    if (!usable(k)) continue;
    const long lo = std::max(0L, k - half_width), hi = std::min(n - 1, k + half_width);
    // Start as the pipeline does: from the equilibrium reading of the window's
    // mean angle, kept off W = 0 where ∂θ̈/∂W vanishes.
    double mean_theta = 0;
    int count = 0;
    for (long j = lo; j <= hi; ++j)
      if (usable(j)) {
        mean_theta += h.theta_rad[j];
        ++count;
      }
    mean_theta /= count;
    double W = model::wind_from_equilibrium_m_s(P, mean_theta);
    if (std::abs(W) < 0.5) W = mean_theta < 0 ? -0.5 : 0.5;
    double sum_r2 = 0, sum_d2 = 0;
    int m = 0;
    for (int iter = 0; iter < 50; ++iter) {
      double jr = 0, jj = 0;
      sum_r2 = 0;
      m = 0;
      for (long j = lo; j <= hi; ++j) {
        if (!usable(j)) continue;
        const estimate::PlanarPartials d =
            estimate::planar_partials(P, h.theta_rad[j], h.theta_dot_rad_s[j], W);
        const double r = h.theta_ddot_rad_s2[j] - d.theta_ddot_rad_s2;
        jr += d.d_wind * r;
        jj += d.d_wind * d.d_wind;
        sum_r2 += r * r;
        ++m;
      }
      sum_d2 = jj;
      if (!(jj > 0)) break;
      const double step = jr / jj;
      W += step;
      if (std::abs(step) < 1e-13 * (1 + std::abs(W))) break;
    }
    if (m == 0 || !std::isfinite(W)) continue;
    out.wind_m_s[k] = W;
    out.residual[k] = std::sqrt(sum_r2 / m);
    grad_norm[k] = std::sqrt(sum_d2);
  }
  std::vector<double> residuals;
  for (double r : out.residual)
    if (std::isfinite(r)) residuals.push_back(r);
  const double sigma_ddot = residuals.empty() ? std::nan("") : median(residuals);
  for (std::size_t k = 0; k < h.size(); ++k) out.sigma_m_s[k] = sigma_ddot / grad_norm[k];
  return out;
}

}  // namespace windbob::web
