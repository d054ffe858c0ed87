#pragma once
// Linear (viscous) damping F = −b ṗ: losses that grow with speed, seen as an
// exponential tail of a free swing.

#include "pipeline/model/effect.h"

namespace windbob::model {

struct LinearDamping {
  static constexpr EffectInfo info{
      .text = {"linear_damping", "linear_damping_kg_s", "b_kg_s", "kg/s",
               "decay at low speed (exponential tail)", "viscous damping F = -b v"},
      .synth_default = 5e-5,
      .domain = non_negative("negative damping would feed the swing"),
      .fit = {.start = 1e-8},
  };

  template <typename P, typename T>
  static Vec3<T> force(const P&, const T& c, const Vec3<T>&, const Vec3<T>& v, const Vec2<T>&) {
    return -c * v;
  }
  template <typename P, typename T>
  static T planar_force(const P& p, const T& c, const T&, const T& theta_dot, const T&) {
    return -c * p.length_m * theta_dot;
  }
};

}  // namespace windbob::model
