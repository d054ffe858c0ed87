#pragma once
// Linear wind shear: the wind grows with height above the rest position,
// w(h) = w (1 + s h), as over a blower's outlet that is not level with the ball.

#include "pipeline/model/effect.h"

namespace windbob::model {

struct WindShear {
  static constexpr EffectInfo info{
      .text = {"wind_shear", "wind_shear_per_m", "s_per_m", "1/m", "wind felt at large deflection",
               "wind grows with height: w (1 + value (z + L))"},
      .synth_default = 0.5,
  };

  template <typename P, typename T>
  static T wind_factor(const P&, const T& c, const T& height_above_rest_m) {
    return T(1) + c * height_above_rest_m;
  }
};

}  // namespace windbob::model
