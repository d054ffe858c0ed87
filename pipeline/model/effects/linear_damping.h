#pragma once
// Linear (viscous) damping F = −b ṗ: losses that grow with speed, seen as an
// exponential tail of a free swing.

#include "pipeline/model/effect.h"
#include "pipeline/model/velocity_loss.h"

namespace windbob::model {

struct LinearDamping : VelocityLoss<LinearDamping> {
  static constexpr EffectInfo info =
      energy_loss({"linear_damping", "linear_damping_kg_s", "b_kg_s", "kg/s",
                   "decay at low speed (exponential tail)", "viscous damping F = -b v"},
                  5e-5, 1e-8);

  // The same b at every speed.
  template <typename P, typename T>
  static T per_speed(const P&, const T& b_kg_s, const T&) {
    return b_kg_s;
  }
};

}  // namespace windbob::model
