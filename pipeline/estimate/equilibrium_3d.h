#pragma once
// The equilibrium estimator in three dimensions: as if the ball hung still at
// every frame. Drag along the horizontal wind and gravity hold it in the
// vertical plane of the wind, so the deflection's horizontal direction
// atan2(y, x) is the wind's direction ψ, and its polar angle
// θ = atan2(√(x² + y²), −z) gives the speed through the model's equilibrium
// (wind_from_equilibrium, the same relation as the planar estimator: the model
// is symmetric about the vertical). Method name "equilibrium_3d".
//
// σ: the in-image scatter of the still start's positions (σ_p, metres, from
// the two components the image measures best), carried through as
// σ_θ = σ_p / L into the speed and σ_ψ = σ_p / (L sin θ) into the direction;
// the depth's larger error when the ball hangs near the vertical is not in it,
// nor the method's bias while the ball swings.

#include "pipeline/estimate/position_history.h"
#include "pipeline/model/parameters.h"

namespace windbob::estimate {

struct Equilibrium3dOptions {
  double position_noise_m = 0;  // σ_p; 0 measures it on the still start
  double still_duration_s = 1.5;
  double min_position_noise_m = 1e-6;
};

WindVectorSeries estimate_equilibrium_3d(const model::ParamsD& params, const PositionHistory& h,
                                         const Equilibrium3dOptions& options = {});

// The still start's scatter of the ball's x and z (pooled std, metres), NaN
// with fewer than 5 positions in it.
double still_position_noise_m(const PositionHistory& h, double still_duration_s);

}  // namespace windbob::estimate
