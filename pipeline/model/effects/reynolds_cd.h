#pragma once
// A drag coefficient that depends on the Reynolds number as a power law,
// C_d(Re) = C_d (Re / Re_ref)^β, with Re_ref the default ball's at 5 m/s.

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

inline constexpr double kReynoldsRef = 1.35e4;  // Re of a 40 mm ball at 5 m/s

struct ReynoldsCd {
  static constexpr EffectInfo info{
      .text = {"reynolds_cd", "reynolds_cd_exponent", "beta", "exponent",
               "drag at different speeds (decay vs amplitude and wind)",
               "C_d(Re) = C_d (Re / 1.35e4)^value"},
      .synth_default = 0.1,
      .domain = within(-1, 1,
                       "no sphere's drag falls faster than Stokes' C_d ∝ Re^-1 or rises as fast as "
                       "Re^1"),
  };

  template <typename P, typename T, typename Along>
  static T drag_factor(const P& p, const T& c, const T& speed, const Along&) {
    using std::pow;
    if (value_of(c) == 0.0) return T(1);
    const T reynolds = p.air_density_kg_m3 * speed * p.ball_diameter_m / p.air_viscosity_pa_s;
    return pow(reynolds / T(kReynoldsRef), c);
  }
};

}  // namespace windbob::model
