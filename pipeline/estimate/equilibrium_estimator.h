#pragma once
// The equilibrium estimator (docs/physics.md): W = sign(θ) sqrt(m g |tan θ| / c) at every frame
// (model::wind_from_equilibrium_m_s), as if the ball hung still at each θ.
// With extra terms in the model (a fit found them), the same idea on the full
// planar equation: the W for which θ̈(θ, θ̇ = 0, W) = 0.

#include "pipeline/estimate/angle_history.h"
#include "pipeline/estimate/still_noise.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

// σ of θ for the estimate's σ (theta_noise in still_noise.h).
struct EquilibriumOptions : AngleNoiseOptions {};

// The wind that holds the ball still at θ (NaN beyond 100 m/s).
double wind_from_equilibrium(const model::ParamsD& params, double theta_rad);

// sigma_m_s is the angle noise carried through the relation, half the spread
// of W(|θ| ± σ) (finite at θ = 0, where dW/dθ is not); it does not include the
// method's bias while the ball swings. Method name "equilibrium".
WindSeries estimate_equilibrium(const model::ParamsD& params, const AngleHistory& history,
                                const EquilibriumOptions& options = {});

}  // namespace windbob::estimate
