#include "pipeline/summary/model_uncertainty.h"

#include <cmath>
#include <limits>

#include "pipeline/estimate/equilibrium_estimator.h"
#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/derived.h"

namespace windbob::estimate {

double wind_sigma_from_fit(const model::ParamsD& P, double wind_m_s,
                           const std::vector<std::string>& names,
                           const std::vector<std::vector<double>>& C) {
  if (!std::isfinite(wind_m_s) || wind_m_s == 0) return 0;
  // The angle is what was measured; it stays where the model puts this wind.
  const double theta = model::equilibrium_theta_rad(P, wind_m_s);
  const fit::GlobalVector g0 = fit::global_vector(P);
  std::vector<int> rows;
  std::vector<double> slope;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto p = fit::global_param_from_name(names[i]);
    if (!p || *p == fit::GlobalParam::time_scale || i >= C.size() || i >= C[i].size()) continue;
    const double var = C[i][i];
    if (!(var > 0)) continue;
    const int j = p->index;
    const double h = 0.1 * std::sqrt(var);
    fit::GlobalVector up = g0, down = g0;
    up[j] += h;
    down[j] -= h;
    const double w_up = wind_from_equilibrium(fit::params_from_global(P, up.data()), theta);
    const double w_down = wind_from_equilibrium(fit::params_from_global(P, down.data()), theta);
    if (!std::isfinite(w_up) || !std::isfinite(w_down)) continue;
    rows.push_back(static_cast<int>(i));
    slope.push_back((w_up - w_down) / (2 * h));
  }
  double u2 = 0;
  for (std::size_t a = 0; a < rows.size(); ++a)
    for (std::size_t b = 0; b < rows.size(); ++b) {
      const double c = C[rows[a]][rows[b]];
      if (std::isfinite(c)) u2 += slope[a] * slope[b] * c;
    }
  return std::sqrt(std::max(0.0, u2));
}

double wind_per_angle(const model::ParamsD& P, double wind_m_s) {
  if (!std::isfinite(wind_m_s) || wind_m_s == 0) return 0;
  const double theta = model::equilibrium_theta_rad(P, wind_m_s);
  const double h = 1e-5;
  const double up = wind_from_equilibrium(P, theta + h), down = wind_from_equilibrium(P, theta - h);
  if (!std::isfinite(up) || !std::isfinite(down)) return std::numeric_limits<double>::quiet_NaN();
  return (up - down) / (2 * h);
}

}  // namespace windbob::estimate
