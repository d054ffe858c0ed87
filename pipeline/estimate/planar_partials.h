#pragma once
// Partial derivatives of the model's planar equation
// θ̈ = model::planar_theta_ddot(P, θ, θ̇, W) with respect to θ, θ̇ and W, every
// effect included: the EKF's Jacobian F and the dynamic estimator's ∂θ̈/∂W.
// Automatic differentiation (Ceres Jets) of the model itself, so a new effect
// needs no derivative of its own.

#include "pipeline/model/parameters.h"

namespace windbob::estimate {

struct PlanarPartials {
  double theta_ddot_rad_s2 = 0;  // the value, equal to planar_theta_ddot
  double d_theta = 0;            // ∂θ̈/∂θ, 1/s²
  double d_theta_dot = 0;        // ∂θ̈/∂θ̇, 1/s
  double d_wind = 0;             // ∂θ̈/∂W, rad/(m s)
};

PlanarPartials planar_partials(const model::ParamsD& params, double theta_rad,
                               double theta_dot_rad_s, double wind_m_s);

}  // namespace windbob::estimate
