#pragma once
// Pivot friction: a constant torque τ opposing rotation, seen as a linear tail
// of a free swing. sign(v) is smoothed over kCoulombSpeed_m_s.

#include <cmath>

#include "pipeline/model/effect.h"
#include "pipeline/model/scalar.h"
#include "pipeline/model/velocity_loss.h"

namespace windbob::model {

inline constexpr double kCoulombSpeed_m_s = 5e-3;  // sign(v) ≈ v / sqrt(v² + v_c²)

struct CoulombFriction : VelocityLoss<CoulombFriction> {
  static constexpr EffectInfo info =
      energy_loss({"coulomb_friction", "coulomb_torque_n_m", "torque_n_m", "N m",
                   "decay at small amplitude (linear tail)",
                   "pivot friction torque opposing rotation"},
                  3e-5, 1e-9);

  // A force of constant size τ / L at the ball whatever its speed (τ at the
  // pivot, L away): per unit speed τ / (L |v|). A zero τ is skipped outright.
  template <typename P, typename T>
  static T per_speed(const P& p, const T& torque_n_m, const T& speed_sq_m2_s2) {
    using std::sqrt;
    if (value_of(torque_n_m) == 0.0) return T(0);
    return torque_n_m /
           (p.length_m * sqrt(speed_sq_m2_s2 + T(kCoulombSpeed_m_s * kCoulombSpeed_m_s)));
  }
};

}  // namespace windbob::model
