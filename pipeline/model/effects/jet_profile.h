#pragma once
// A blower's jet: the wind falls off away from the jet's axis (at the rest
// height) as a Gaussian, w(h) = w exp(−κ h²). The fit frees κ, which can reach
// 0 (a uniform wind); people read the half-width σ = 1/√(2κ).

#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

struct JetProfile {
  static double half_width(double kappa) {
    return kappa > 0 ? 1.0 / std::sqrt(2 * kappa) : std::numeric_limits<double>::infinity();
  }
  static double half_width_slope(double kappa) {
    return kappa > 0 ? -std::pow(2 * kappa, -1.5) : std::numeric_limits<double>::quiet_NaN();
  }
  static double kappa(double half_width_m) {
    if (!(half_width_m > 0))
      throw std::invalid_argument("jet_profile: the half-width must be > 0 m");
    return 1 / (2 * half_width_m * half_width_m);
  }

  static constexpr EffectInfo info{
      .text = {"jet_profile", "jet_curvature_per_m2", "half_width_m", "m",
               "wind felt at large deflection, falling off faster the further out (a jet's core)",
               "Gaussian jet across the height: w exp(-h^2 / (2 value^2))"},
      .synth_default = 0.15,
      .domain = non_negative("a jet is fastest on its axis: a wind that grows away from the rest "
                             "position is not a jet"),
      .domain_on_fitted = true,
      .scale = {&half_width, &half_width_slope, &kappa},
  };

  template <typename P, typename T>
  static T wind_factor(const P&, const T& c, const T& height_above_rest_m) {
    using std::exp;
    if (value_of(c) == 0.0) return T(1);
    return exp(-c * height_above_rest_m * height_above_rest_m);
  }
};

}  // namespace windbob::model
