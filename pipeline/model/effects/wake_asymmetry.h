#pragma once
// Wake asymmetry: swinging downwind the ball runs into its own wake and feels
// less drag, C_d × (1 − a tanh(ṗ·ŵ / v_ref)).

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

struct WakeAsymmetry {
  static constexpr double kWakeSpeed_m_s = 0.05;  // sign(v·ŵ) ≈ tanh(v·ŵ / v_ref)

  static constexpr EffectInfo info{
      .text = {"wake_asymmetry", "wake_asymmetry", "a", "fraction",
               "drag swinging with vs against the wind",
               "drag x (1 - a tanh(v.w / 0.05 m/s)): less swinging downwind"},
      .synth_default = 0.1,
      .domain = {.min = -1,
                 .max = 1,
                 .open = true,
                 .reason =
                     "the drag's difference with and against the wind cannot exceed the drag"},
  };

  template <typename P, typename T, typename Along>
  static T drag_factor(const P&, const T& c, const T&, const Along& along_m_s) {
    using std::tanh;
    if (value_of(c) == 0.0) return T(1);
    return T(1) - c * tanh(along_m_s() / T(kWakeSpeed_m_s));
  }
};

}  // namespace windbob::model
