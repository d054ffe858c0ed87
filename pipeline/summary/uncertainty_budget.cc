#include "pipeline/summary/uncertainty_budget.h"

#include <cmath>
#include <limits>

#include "pipeline/model/derived.h"
#include "pipeline/summary/model_uncertainty.h"

namespace windbob::estimate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// |∂W/∂p| of one fitted global (named as the fit tables name it) at the
// measured angle: the 1×1 covariance σ² gives |∂W/∂p| σ.
double sensitivity(const model::ParamsD& P, double wind_m_s, const char* name, double sigma) {
  if (!(sigma > 0)) return kNaN;
  return wind_sigma_from_fit(P, wind_m_s, {name}, {{sigma * sigma}}) / sigma;
}

}  // namespace

UncertaintyBudget uncertainty_budget(const model::ParamsD& P, const BudgetInputs& in) {
  UncertaintyBudget b;
  const double W = in.wind_m_s;
  const double dw_dtheta = std::abs(wind_per_angle(P, W));
  const double theta = model::equilibrium_theta_rad(P, W);

  b.lines.push_back({"turbulence", in.u_scatter_m_s, "m/s", 1.0, in.u_scatter_m_s});
  b.lines.push_back(
      {"tracking", in.theta_tracking_rad, "rad", dw_dtheta, dw_dtheta * in.theta_tracking_rad});
  const double dtheta_dpx = 2 * std::sin(0.5 * std::abs(theta)) / in.pivot_to_rest_px;
  b.lines.push_back({"pivot", in.pivot_sigma_px, "px", dw_dtheta * dtheta_dpx,
                     dw_dtheta * dtheta_dpx * in.pivot_sigma_px});
  const double dw_dcd = sensitivity(P, W, "cd", in.cd_sigma);
  const double u_cd = std::isfinite(dw_dcd) ? dw_dcd * in.cd_sigma : 0.0;
  b.lines.push_back({"drag_coefficient", in.cd_sigma, "1", dw_dcd, u_cd});
  // What the fit's uncertainty holds beyond C_d alone (other fitted terms,
  // their correlations, a leave-one-run-out refit's larger spread).
  const double fitted = std::isfinite(in.u_fitted_m_s) ? in.u_fitted_m_s : 0.0;
  b.lines.push_back(
      {"fitted_other", kNaN, "", kNaN, std::sqrt(std::max(0.0, fitted * fitted - u_cd * u_cd))});
  const double dw_dl = sensitivity(P, W, "length_m", in.string_length_sigma_m);
  b.lines.push_back({"string_length", in.string_length_sigma_m, "m", dw_dl,
                     in.length_fitted ? 0.0 : dw_dl * in.string_length_sigma_m});
  const double dw_dfps = sensitivity(P, W, "time_scale", in.fps_sigma);
  b.lines.push_back({"frame_rate", in.fps_sigma, "1", dw_dfps, dw_dfps * in.fps_sigma});
  if (in.model_choice_m_s > 0)
    b.lines.push_back({"model_choice", kNaN, "", kNaN, in.model_choice_m_s});

  double u2 = 0;
  for (const BudgetLine& l : b.lines)
    if (std::isfinite(l.u_m_s)) u2 += l.u_m_s * l.u_m_s;
  b.combined_m_s = std::sqrt(u2);
  return b;
}

}  // namespace windbob::estimate
