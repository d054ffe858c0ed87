#pragma once
// Physical parameters of the ball-on-a-string pendulum (docs/physics.md), templated on
// the scalar so Ceres Jets can flow through any of them during a fit.

#include <array>
#include <cmath>
#include <numbers>

#include "pipeline/model/effect_terms.h"
#include "pipeline/model/scalar.h"

namespace windbob::model {

// Coefficients of the physical effects beyond the base model, one per entry of
// the registry (effect_registry.h), in its order and fit units. All zero (and
// buoyancy off) is the base model. The synthetic generator switches effects on
// as hidden effects; the discrepancy workflow fits them as candidates.
template <typename T>
struct ExtraTerms {
  std::array<T, kNumEffects> coeff{};
  bool buoyancy = false;  // weight (m − ρ V) g; switched on with added mass

  T& operator[](int i) { return coeff[i]; }
  const T& operator[](int i) const { return coeff[i]; }
  template <typename E>
  T& of() {
    return coeff[effect_index<E>()];
  }
  template <typename E>
  const T& of() const {
    return coeff[effect_index<E>()];
  }
  // Every coefficient zero and buoyancy off.
  bool base() const {
    for (const T& c : coeff)
      if (value_of(c) != 0.0) return false;
    return !buoyancy;
  }

  template <typename U>
  ExtraTerms<U> cast() const {
    ExtraTerms<U> o;
    for (int i = 0; i < kNumEffects; ++i) o.coeff[i] = U(coeff[i]);
    o.buoyancy = buoyancy;
    return o;
  }
};

template <typename T>
struct Params {
  T ball_mass_kg{0.0027};
  T ball_diameter_m{0.040};
  T length_m{0.60};  // pivot to ball centre: string length + D/2
  T air_density_kg_m3{1.225};
  T air_viscosity_pa_s{1.81e-5};
  T gravity_m_s2{9.81};
  T drag_coefficient{0.45};
  ExtraTerms<T> terms;

  T radius_m() const { return ball_diameter_m / T(2); }
  T area_m2() const { return T(std::numbers::pi) * radius_m() * radius_m(); }
  T volume_m3() const {
    return T(4.0 / 3.0 * std::numbers::pi) * radius_m() * radius_m() * radius_m();
  }
  // c = ½ ρ C_d A, so that F_D = −c |u| u.
  T drag_constant_kg_m() const { return T(0.5) * air_density_kg_m3 * drag_coefficient * area_m2(); }
  // Mass that accelerates: the ball plus the air it drags along.
  T inertial_mass_kg() const { return ball_mass_kg + effects_inertial_mass_kg(*this); }
  // Mass that gravity pulls on, less buoyancy when that term is on.
  T gravitational_mass_kg() const {
    return terms.buoyancy ? ball_mass_kg - air_density_kg_m3 * volume_m3() : ball_mass_kg;
  }

  template <typename U>
  Params<U> cast() const {
    Params<U> o;
    o.ball_mass_kg = U(ball_mass_kg);
    o.ball_diameter_m = U(ball_diameter_m);
    o.length_m = U(length_m);
    o.air_density_kg_m3 = U(air_density_kg_m3);
    o.air_viscosity_pa_s = U(air_viscosity_pa_s);
    o.gravity_m_s2 = U(gravity_m_s2);
    o.drag_coefficient = U(drag_coefficient);
    o.terms = terms.template cast<U>();
    return o;
  }
};

using ParamsD = Params<double>;

}  // namespace windbob::model
