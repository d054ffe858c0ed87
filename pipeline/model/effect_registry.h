#pragma once
// The registry of physical effects: one line an effect. Everything that handles
// effects — the model's two forms, parameter blocks, JSON, the fit, the
// candidate library of the discrepancy workflow and the generator's catalogue —
// iterates over this list, so a new effect is its file in effects/ (see
// effect.h for what it may define) and one line here.

#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <utility>

#include "pipeline/model/effect.h"
#include "pipeline/model/effects/added_mass.h"
#include "pipeline/model/effects/coulomb_friction.h"
#include "pipeline/model/effects/jet_profile.h"
#include "pipeline/model/effects/linear_damping.h"
#include "pipeline/model/effects/pivot_stiffness.h"
#include "pipeline/model/effects/reynolds_cd.h"
#include "pipeline/model/effects/string_drag.h"
#include "pipeline/model/effects/wake_asymmetry.h"
#include "pipeline/model/effects/wind_shear.h"

namespace windbob::model {

// The order is the layout of the coefficients (ExtraTerms) and of the effect
// part of the fit's parameter block; the diagnosis breaks ties by it.
using Effects = std::tuple<AddedMass,        //
                           LinearDamping,    //
                           CoulombFriction,  //
                           PivotStiffness,   //
                           ReynoldsCd,       //
                           WindShear,        //
                           WakeAsymmetry,    //
                           JetProfile,       //
                           StringDrag>;

inline constexpr int kNumEffects = static_cast<int>(std::tuple_size_v<Effects>);

// Calls f(std::integral_constant<int, i>{}, E{}) for every effect E at index i.
template <typename F>
constexpr void for_each_effect(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::integral_constant<int, static_cast<int>(I)>{}, std::tuple_element_t<I, Effects>{}),
     ...);
  }
  (std::make_index_sequence<kNumEffects>{});
}

// Index of effect E in the registry.
template <typename E>
constexpr int effect_index() {
  int index = -1;
  for_each_effect([&](auto i, auto e) {
    if constexpr (std::is_same_v<decltype(e), E>) index = i;
  });
  return index;
}

// Every effect's description, in registry order.
inline const std::array<EffectInfo, kNumEffects>& effect_infos() {
  static const std::array<EffectInfo, kNumEffects> all = [] {
    std::array<EffectInfo, kNumEffects> a{};
    for_each_effect([&](auto i, auto e) { a[i] = decltype(e)::info; });
    return a;
  }();
  return all;
}

// Index of the effect with this id, or -1.
inline int find_effect_index(std::string_view id) {
  for (int i = 0; i < kNumEffects; ++i)
    if (id == effect_infos()[i].text.id) return i;
  return -1;
}

// Index of the effect whose fitted coefficient is named `param`, or -1.
inline int find_effect_param(std::string_view param) {
  for (int i = 0; i < kNumEffects; ++i)
    if (param == effect_infos()[i].text.param) return i;
  return -1;
}

// The magnitude people read from a coefficient, and back.
inline double effect_magnitude_of(const EffectInfo& e, double coefficient) {
  return e.scale.magnitude_of ? e.scale.magnitude_of(coefficient) : coefficient;
}
inline double effect_magnitude_slope(const EffectInfo& e, double coefficient) {
  return e.scale.magnitude_slope ? e.scale.magnitude_slope(coefficient) : 1.0;
}
inline double effect_coefficient_of(const EffectInfo& e, double magnitude) {
  return e.scale.coefficient_of ? e.scale.coefficient_of(magnitude) : magnitude;
}

}  // namespace windbob::model
