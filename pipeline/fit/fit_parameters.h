#pragma once
// The quantities a trajectory fit can free: model parameters shared by every run
// of a campaign (drag coefficient, each effect's coefficient, length, the
// camera's time scale) and nuisance terms of one run (initial state, time and angle offsets,
// wind). Names are the `param` column of the `fit` table.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "pipeline/model/effect_registry.h"
#include "pipeline/model/parameters.h"

namespace windbob::fit {

// Shared by all runs: the drag coefficient, one coefficient per registered
// effect (model/effect_registry.h, in its order), the pendulum length and the
// camera's time scale (true time per stated time, f_stated / f_true). The index
// is the position in the global parameter block.
struct GlobalParam {
  int index = 0;

  static const GlobalParam cd, length, time_scale;
  static constexpr GlobalParam effect(int effect_index) { return {1 + effect_index}; }
  template <typename E>
  static constexpr GlobalParam of() {
    return effect(model::effect_index<E>());
  }
  // The registry index when this is an effect's coefficient.
  std::optional<int> effect_index() const {
    if (index >= 1 && index <= model::kNumEffects) return index - 1;
    return std::nullopt;
  }
  auto operator<=>(const GlobalParam&) const = default;
};
inline constexpr int kNumGlobalParams = model::kNumEffects + 3;
inline constexpr GlobalParam GlobalParam::cd{0};
inline constexpr GlobalParam GlobalParam::length{model::kNumEffects + 1};
inline constexpr GlobalParam GlobalParam::time_scale{model::kNumEffects + 2};

// Per run. The order is the layout of each run's nuisance block.
enum class RunParam {
  theta0,        // θ at the start of the fit window (rad)
  theta_dot0,    // θ̇ there (rad/s)
  time_offset,   // when that state holds, relative to the first sample (s, ≤ 0)
  angle_offset,  // constant added to the simulated angle (rad)
  wind,          // steady wind at the rest height over the window (m/s)
};
inline constexpr int kNumRunParams = 5;

std::string_view name(GlobalParam p);  // "cd", "added_mass_coeff", …
std::string_view name(RunParam p);     // "theta0_rad", …
std::optional<GlobalParam> global_param_from_name(std::string_view s);

using GlobalVector = std::array<double, kNumGlobalParams>;

// Block values from model parameters. Buoyancy is not in the block: it is a
// switch of the base parameters (on whenever added mass is fitted).
GlobalVector global_vector(const model::ParamsD& params, double time_scale = 1.0);

// Writes the block into a copy of `base`, for any scalar (Ceres Jets in a fit).
template <typename T>
model::Params<T> params_from_global(const model::ParamsD& base, const T* g) {
  model::Params<T> P = base.template cast<T>();
  P.drag_coefficient = g[GlobalParam::cd.index];
  for (int e = 0; e < model::kNumEffects; ++e) P.terms[e] = g[GlobalParam::effect(e).index];
  P.length_m = g[GlobalParam::length.index];
  return P;
}

}  // namespace windbob::fit
