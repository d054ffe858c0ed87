#pragma once
// How well the fitted model pins a steady wind down: the wind that holds the
// ball at the measured angle moves when a fitted parameter (C_d, an added
// effect's magnitude, the length) moves within its covariance. First-order
// propagation (GUM, JCGM 100 §5.1) with central differences.

#include <string>
#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::estimate {

// A covariance over named fitted globals (the fit tables' names).
struct ParameterCovariance {
  std::vector<std::string> names;
  std::vector<std::vector<double>> matrix;
};

// Standard uncertainty (m/s) of `wind_m_s`, the steady wind that holds the ball
// at its equilibrium angle under `params`, from the covariance of the fitted
// globals. `names` label the covariance's rows as the fit tables do ("cd",
// "wind_shear_per_m", …; per-run terms "name@run", which are ignored, as is the time
// scale, which leaves an equilibrium unchanged). NaN entries count as 0.
double wind_sigma_from_fit(const model::ParamsD& params, double wind_m_s,
                           const std::vector<std::string>& names,
                           const std::vector<std::vector<double>>& covariance);

// dW/dθ (m/s per rad) of the steady wind at the equilibrium angle where the
// model puts `wind_m_s`: what an angle error does to the wind.
double wind_per_angle(const model::ParamsD& params, double wind_m_s);

}  // namespace windbob::estimate
