#pragma once
// Gust intensity from the unmodelled motion of a ball in (nominally) steady
// wind: the residual's spectrum divided by the pendulum's linear response to a
// wind change, |H(f)|² with H = G / (−ω² − a − iωb) about the equilibrium
// (a = ∂θ̈/∂θ, b = ∂θ̈/∂θ̇, G = ∂θ̈/∂W), summed up to a few times the
// pendulum frequency, with the white measurement noise subtracted.

#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::diagnose {

struct GustEstimate {
  double wind_std_m_s = 0;
  double intensity = 0;  // wind_std / W
  // Static response of θ to a 100 % change of the wind, |G / a|·W: how strongly
  // this run feels gusts of a given intensity (against measurement errors, which
  // do not grow with the wind), the weight of its estimate in a campaign's.
  double gain_rad = 0;
};

// `t_s`, `residual_rad`: the settled part of a wind run; `noise_rad` the white
// measurement noise; W the run's mean wind.
GustEstimate estimate_gusts(const model::ParamsD& params, double wind_m_s,
                            const std::vector<double>& t_s, const std::vector<double>& residual_rad,
                            double noise_rad, double max_frequency_factor = 3.0);

}  // namespace windbob::diagnose
