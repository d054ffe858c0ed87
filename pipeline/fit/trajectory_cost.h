#pragma once
// The residual of one run, templated for Ceres automatic differentiation:
// integrate the planar model from the run's initial state through every sample
// time (model time = time_scale × stated time) and compare with the measured θ.

#include <algorithm>
#include <cmath>
#include <vector>

#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/pendulum.h"
#include "pipeline/model/scalar.h"

namespace windbob::fit {

// Parameter blocks: [0] the global block (kNumGlobalParams), [1] the run's
// nuisance block (kNumRunParams). Residuals: θ_measured − θ_simulated over the
// first `n` samples of `t_s`/`theta_rad`.
struct RunTrajectoryCost {
  model::ParamsD base;
  const std::vector<double>* t_s = nullptr;
  const std::vector<double>* theta_rad = nullptr;  // null: output simulated θ
  int n = 0;
  double max_step_s = 1.0 / 150;

  template <typename T>
  bool operator()(T const* const* blocks, T* out) const {
    using model::value_of;
    const T* g = blocks[0];
    const T* r = blocks[1];
    const model::Params<T> P = params_from_global<T>(base, g);
    const T& scale = g[GlobalParam::time_scale.index];
    const T& wind = r[static_cast<int>(RunParam::wind)];
    const T& offset_s = r[static_cast<int>(RunParam::time_offset)];
    const T& angle_offset = r[static_cast<int>(RunParam::angle_offset)];
    T theta = r[static_cast<int>(RunParam::theta0)];
    T theta_dot = r[static_cast<int>(RunParam::theta_dot0)];
    const double t0 = (*t_s)[0];
    T tau(0);  // model time of (theta, theta_dot); the initial state holds at τ = 0
    for (int k = 0; k < n; ++k) {
      const T target = scale * (T((*t_s)[k] - t0) - offset_s);
      const double span = value_of(target - tau);
      if (span > 0) {
        const int steps = std::max(1, static_cast<int>(std::ceil(span / max_step_s - 1e-9)));
        const T h = (target - tau) / T(steps);
        for (int i = 0; i < steps; ++i) model::planar_rk4_step(P, wind, h, &theta, &theta_dot);
        tau = target;
      }
      if (!std::isfinite(value_of(theta))) return false;
      const T sim = theta + angle_offset;
      out[k] = theta_rad ? T((*theta_rad)[k]) - sim : sim;
    }
    return true;
  }
};

}  // namespace windbob::fit
