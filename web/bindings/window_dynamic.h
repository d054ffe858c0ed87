#pragma once
// The dynamic estimator for the page. The pipeline's (pipeline/estimate/
// dynamic_estimator.cc) solves its window least squares with Ceres, which is not
// built for the browser; this solves the same one-parameter problem — the W that
// makes θ̈ = model::planar_theta_ddot(θ, θ̇, W) hold over frames k−h … k+h — by
// Gauss–Newton with the analytic ∂θ̈/∂W of estimate::planar_partials.

#include "pipeline/estimate/angle_history.h"
#include "pipeline/model/parameters.h"

namespace windbob::web {

// Method "dynamic"; residual is the window's RMS equation residual (rad/s²),
// sigma_m_s the median residual carried through ∂θ̈/∂W (no still start here).
estimate::WindSeries estimate_dynamic_gauss_newton(const model::ParamsD& params,
                                                   const estimate::AngleHistory& history,
                                                   int window_half_width);

}  // namespace windbob::web
