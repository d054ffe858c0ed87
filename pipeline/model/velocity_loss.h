#pragma once
// A loss that opposes the ball's velocity, F = −k v, where the effect's law
// gives k, the force per unit speed, from its coefficient and the speed:
//
//   template <typename P, typename T>
//   static T per_speed(const P&, const T& c, const T& speed_sq_m2_s2);
//
// An effect derives from VelocityLoss<Effect> and gets both forms of the
// force (effect.h) from that one law.

#include "pipeline/model/effect.h"

namespace windbob::model {

template <typename Law>
struct VelocityLoss {
  template <typename P, typename T>
  static Vec3<T> force(const P& p, const T& c, const Vec3<T>&, const Vec3<T>& v, const Vec2<T>&) {
    return -Law::per_speed(p, c, v.squaredNorm()) * v;
  }
  // In the plane the velocity is L θ̇ along e_θ.
  template <typename P, typename T>
  static T planar_force(const P& p, const T& c, const T&, const T& theta_dot, const T&) {
    const T v = p.length_m * theta_dot;
    return -Law::per_speed(p, c, v * v) * v;
  }
};

}  // namespace windbob::model
