#pragma once
// Pivot stiffness: a taped or knotted string resists bending, a torque −kθ
// towards the vertical.

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

struct PivotStiffness {
  static constexpr EffectInfo info{
      .text = {"pivot_stiffness", "pivot_stiffness_n_m_rad", "k_n_m_rad", "N m/rad",
               "restoring torque (shorter period, smaller deflection)",
               "torsional stiffness of the taped string, torque -k θ"},
      .synth_default = 3e-4,
      .domain = non_negative(
          "a bent string or tape resists rotation, it does not push the ball away from rest"),
      .fit = {.start = 1e-7},
  };

  // Torque −kθ about the pivot is a force kθ/L along the tangent towards the
  // downward vertical; that tangent, (I − n nᵀ)(−ẑ), has length sin θ.
  template <typename P, typename T>
  static Vec3<T> force(const P& par, const T& c, const Vec3<T>& p, const Vec3<T>&, const Vec2<T>&) {
    using std::atan2;
    using std::sqrt;
    if (value_of(c) == 0.0) return Vec3<T>::Zero();
    const Vec3<T> n = p / p.norm();
    const T horiz = sqrt(n.x() * n.x() + n.y() * n.y() + T(1e-24));
    const T theta = atan2(horiz, -n.z());
    const T theta_over_sin = value_of(horiz) < 1e-6 ? T(1) : theta / horiz;
    const Vec3<T> down(T(0), T(0), T(-1));
    const Vec3<T> tangent_down = down - n * n.dot(down);
    return (c * theta_over_sin / par.length_m) * tangent_down;
  }
  template <typename P, typename T>
  static T planar_force(const P& p, const T& c, const T& theta, const T&, const T&) {
    return -c * theta / p.length_m;
  }
};

}  // namespace windbob::model
