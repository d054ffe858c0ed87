#pragma once
// The registry's effects summed into the model's terms: each hook an effect
// defines (effect.h) is applied in registry order. Generic in the parameter
// type P (Params<T>) so that parameters.h can use it for the masses.

#include "pipeline/model/effect_registry.h"

namespace windbob::model {

// Mass the effects add to what accelerates.
template <typename P>
auto effects_inertial_mass_kg(const P& p) {
  using T = std::decay_t<decltype(p.ball_mass_kg)>;
  T sum(0);
  for_each_effect([&](auto i, auto e) {
    using E = decltype(e);
    const T& c = p.terms.coeff[i];
    if constexpr (requires { E::inertial_mass_kg(p, c); }) sum += E::inertial_mass_kg(p, c);
  });
  return sum;
}

// The wind at `height_above_rest_m` over the wind at the rest height.
template <typename P, typename T>
T effects_wind_factor(const P& p, const T& height_above_rest_m) {
  T f(1);
  for_each_effect([&](auto i, auto e) {
    using E = decltype(e);
    const T& c = p.terms.coeff[i];
    if constexpr (requires { E::wind_factor(p, c, height_above_rest_m); })
      f = f * E::wind_factor(p, c, height_above_rest_m);
  });
  return f;
}

// C_d with the effects that change it; `speed` = |ṗ − w|, `along()` the ball's
// speed along the wind (evaluated only by effects that need it).
template <typename P, typename T, typename Along>
T effects_drag_coefficient(const P& p, const T& speed, const Along& along) {
  T cd = p.drag_coefficient;
  for_each_effect([&](auto i, auto e) {
    using E = decltype(e);
    const T& c = p.terms.coeff[i];
    if constexpr (requires { E::drag_factor(p, c, speed, along); })
      cd = cd * E::drag_factor(p, c, speed, along);
  });
  return cd;
}

// Adds each effect's force on the ball at p with velocity v, in the wind `wind`
// at the rest height (Cartesian form).
template <typename P, typename T>
void add_effect_forces(const P& par, const Vec3<T>& p, const Vec3<T>& v, const Vec2<T>& wind,
                       Vec3<T>* F) {
  for_each_effect([&](auto i, auto e) {
    using E = decltype(e);
    const T& c = par.terms.coeff[i];
    if constexpr (requires { E::force(par, c, p, v, wind); }) *F += E::force(par, c, p, v, wind);
  });
}

// Adds each effect's force along e_θ in the wind W at the rest height (planar form).
template <typename P, typename T>
void add_effect_planar_forces(const P& par, const T& theta, const T& theta_dot, const T& W,
                              T* force) {
  for_each_effect([&](auto i, auto e) {
    using E = decltype(e);
    const T& c = par.terms.coeff[i];
    if constexpr (requires { E::planar_force(par, c, theta, theta_dot, W); })
      *force += E::planar_force(par, c, theta, theta_dot, W);
  });
}

}  // namespace windbob::model
