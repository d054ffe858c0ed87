#include "pipeline/estimate/equilibrium_estimator.h"

#include <algorithm>
#include <cmath>

#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/derived.h"

namespace windbob::estimate {

WindSeries estimate_equilibrium(const model::ParamsD& P, const AngleHistory& h,
                                const EquilibriumOptions& o) {
  h.validate(false);
  double sigma = o.measurement_noise_rad;
  if (!(sigma > 0)) sigma = still_theta_noise_rad(h, o.still_duration_s);
  if (!std::isfinite(sigma)) sigma = 0;
  sigma = std::max(sigma, o.min_measurement_noise_rad);

  WindSeries out = WindSeries::empty_like(h, "equilibrium");
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!h.has_theta(k)) continue;
    const double th = h.theta_rad[k];
    out.wind_m_s[k] = model::wind_from_equilibrium_m_s(P, th);
    const double hi = model::wind_from_equilibrium_m_s(P, std::abs(th) + sigma);
    const double lo = model::wind_from_equilibrium_m_s(P, std::max(std::abs(th) - sigma, 0.0));
    out.sigma_m_s[k] = 0.5 * (hi - lo);
  }
  return out;
}

}  // namespace windbob::estimate
