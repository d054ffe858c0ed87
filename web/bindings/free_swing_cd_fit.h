#pragma once
// C_d from a free swing in the browser: the one-parameter least-squares fit of
// the model's simulated θ(t) (released from rest at the first measured angle, in
// still air) to the measured θ(t), minimised over C_d with Boost.Math's Brent
// search. The pipeline fits more (pivot, θ0, θ̇0, …) with Ceres; this is the
// classroom version: the decay of the swing is what C_d sets.

#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::web {

struct CdFit {
  double drag_coefficient = 0;
  double rms_rad = 0;  // RMS of measured − simulated θ at the best C_d
  int evaluations = 0;
};

// t_s increasing, theta_rad the same length (NaN: no ball); searches C_d in
// [cd_min, cd_max]. Throws std::invalid_argument on too few finite samples.
CdFit fit_free_swing_cd(const model::ParamsD& params, const std::vector<double>& t_s,
                        const std::vector<double>& theta_rad, double cd_min, double cd_max);

}  // namespace windbob::web
