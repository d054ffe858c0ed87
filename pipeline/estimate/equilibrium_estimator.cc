#include "pipeline/estimate/equilibrium_estimator.h"

#include <algorithm>
#include <cmath>

#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/derived.h"
#include "pipeline/model/pendulum.h"

namespace windbob::estimate {
namespace {

// W with θ̈(θ, 0, W) = 0 in the full planar model, by bisection on W between 0
// and 100 m/s on θ's side (θ̈ grows with the wind pushing towards θ).
double wind_from_equilibrium_full(const model::ParamsD& P, double theta) {
  const double side = theta < 0 ? -1.0 : 1.0;
  auto f = [&](double w) {
    return side * model::planar_theta_ddot<double>(P, theta, 0.0, side * w);
  };
  double lo = 0, hi = 100;
  if (f(lo) >= 0) return 0;  // stiffness or friction alone holds it there
  if (f(hi) <= 0) return std::nan("");
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return side * 0.5 * (lo + hi);
}

}  // namespace

double wind_from_equilibrium(const model::ParamsD& P, double theta_rad) {
  return P.terms.base() ? model::wind_from_equilibrium_m_s(P, theta_rad)
                        : wind_from_equilibrium_full(P, theta_rad);
}

WindSeries estimate_equilibrium(const model::ParamsD& P, const AngleHistory& h,
                                const EquilibriumOptions& o) {
  h.validate(false);
  const double sigma =
      theta_noise(h, o.measurement_noise_rad, o.still_duration_s, o.min_measurement_noise_rad)
          .sigma_rad;

  WindSeries out = WindSeries::empty_like(h, "equilibrium");
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!h.has_theta(k)) continue;
    const double th = h.theta_rad[k];
    const double w = wind_from_equilibrium(P, th);
    out.wind_m_s[k] = w;
    // Half the spread of W over θ ± σ, on θ's side (finite at θ = 0).
    const double side = th < 0 ? -1.0 : 1.0, a = std::abs(th);
    const double hi = wind_from_equilibrium(P, side * (a + sigma));
    const double lo = wind_from_equilibrium(P, side * std::max(a - sigma, 0.0));
    out.sigma_m_s[k] = 0.5 * std::abs(hi - lo);
  }
  return out;
}

}  // namespace windbob::estimate
