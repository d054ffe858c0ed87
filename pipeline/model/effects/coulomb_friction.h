#pragma once
// Pivot friction: a constant torque τ opposing rotation, seen as a linear tail
// of a free swing. sign(v) is smoothed over kCoulombSpeed_m_s.

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

inline constexpr double kCoulombSpeed_m_s = 5e-3;  // sign(v) ≈ v / sqrt(v² + v_c²)

struct CoulombFriction {
  static constexpr EffectInfo info{
      .text = {"coulomb_friction", "coulomb_torque_n_m", "torque_n_m", "N m",
               "decay at small amplitude (linear tail)", "pivot friction torque opposing rotation"},
      .synth_default = 3e-5,
      .domain = non_negative("friction only takes energy out"),
      .fit = {.start = 1e-9},
  };

  template <typename P, typename T>
  static Vec3<T> force(const P& p, const T& c, const Vec3<T>&, const Vec3<T>& v, const Vec2<T>&) {
    using std::sqrt;
    if (value_of(c) == 0.0) return Vec3<T>::Zero();
    const T vs = sqrt(v.squaredNorm() + T(kCoulombSpeed_m_s * kCoulombSpeed_m_s));
    return -(c / p.length_m) * v / vs;
  }
  template <typename P, typename T>
  static T planar_force(const P& p, const T& c, const T&, const T& theta_dot, const T&) {
    using std::sqrt;
    if (value_of(c) == 0.0) return T(0);
    const T v = p.length_m * theta_dot;
    return -(c / p.length_m) * v / sqrt(v * v + T(kCoulombSpeed_m_s * kCoulombSpeed_m_s));
  }
};

}  // namespace windbob::model
