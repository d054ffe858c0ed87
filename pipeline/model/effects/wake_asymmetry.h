#pragma once
// Wake asymmetry: swinging downwind the ball runs into its own wake and feels
// less drag, C_d × (1 − a tanh(ṗ·ŵ / v_ref)).

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

inline constexpr double kWakeSpeed_m_s = 0.05;  // sign(v·ŵ) ≈ tanh(v·ŵ / v_ref)

struct WakeAsymmetry {
  static constexpr EffectInfo info{
      .id = "wake_asymmetry",
      .param = "wake_asymmetry",
      .magnitude = "a",
      .unit = "fraction",
      .acts_on = "drag swinging with vs against the wind",
      .meaning = "drag x (1 - a tanh(v.w / 0.05 m/s)): less swinging downwind",
      .synth_default = 0.1,
      .domain_min = -1,
      .domain_max = 1,
      .domain_open = true,
      .domain_reason = "the drag's difference with and against the wind cannot exceed the drag",
  };

  template <typename P, typename T, typename Along>
  static T drag_factor(const P&, const T& c, const T&, const Along& along_m_s) {
    using std::tanh;
    if (value_of(c) == 0.0) return T(1);
    return T(1) - c * tanh(along_m_s() / T(kWakeSpeed_m_s));
  }
};

}  // namespace windbob::model
