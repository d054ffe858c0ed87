#include "pipeline/estimate/equilibrium_3d.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pipeline/estimate/equilibrium_estimator.h"

namespace windbob::estimate {

double still_position_noise_m(const PositionHistory& h, double still_duration_s) {
  std::vector<Eigen::Vector2d> xz;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (h.t_s[k] - h.t_s.front() > still_duration_s) break;
    if (h.has_position(k)) xz.emplace_back(h.p_m[k].x(), h.p_m[k].z());
  }
  if (xz.size() < 5) return std::nan("");
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : xz) mean += q / static_cast<double>(xz.size());
  double sq = 0;
  for (const auto& q : xz) sq += (q - mean).squaredNorm();
  return std::sqrt(sq / (2.0 * static_cast<double>(xz.size() - 1)));
}

WindVectorSeries estimate_equilibrium_3d(const model::ParamsD& P, const PositionHistory& h,
                                         const Equilibrium3dOptions& o) {
  h.validate();
  WindVectorSeries s = WindVectorSeries::empty_like(h, "equilibrium_3d");
  double sigma_p = o.position_noise_m;
  if (!(sigma_p > 0)) sigma_p = still_position_noise_m(h, o.still_duration_s);
  if (!std::isfinite(sigma_p)) sigma_p = o.min_position_noise_m;
  sigma_p = std::max(sigma_p, o.min_position_noise_m);
  const double L = P.length_m;
  const double sigma_theta = sigma_p / L;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!h.has_position(k)) continue;
    const Eigen::Vector3d& p = h.p_m[k];
    const double horiz = std::hypot(p.x(), p.y());
    const double theta = std::atan2(horiz, -p.z());
    s.speed_m_s[k] = wind_from_equilibrium(P, theta);
    // Half the spread of W(θ ± σ), finite at θ = 0 where dW/dθ is not.
    const double lo = wind_from_equilibrium(P, std::max(0.0, theta - sigma_theta));
    const double hi = wind_from_equilibrium(P, theta + sigma_theta);
    s.speed_sigma_m_s[k] = 0.5 * (hi - lo);
    if (horiz > 0) {
      s.dir_deg[k] = wind_direction_deg(p.x(), p.y());
      s.dir_sigma_deg[k] = std::min(180.0, sigma_p / horiz * 180 / std::numbers::pi);
    }
  }
  return s;
}

}  // namespace windbob::estimate
