#pragma once
// The quantities a trajectory fit can free: model parameters shared by every run
// of a campaign (drag coefficient, each extra term, length, the camera's time
// scale) and nuisance terms of one run (initial state, time and angle offsets,
// wind). Names are the `param` column of the `fit` table.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "pipeline/model/parameters.h"

namespace windbob::fit {

// Shared by all runs. The order is the layout of the global parameter block.
enum class GlobalParam {
  cd,                 // drag coefficient C_d
  added_mass_coeff,   // added_mass: C_a (buoyancy switched on with it)
  linear_damping,     // linear_damping: b in kg/s
  coulomb_friction,   // coulomb_friction: pivot torque in N·m
  pivot_stiffness,    // pivot_stiffness: k in N·m/rad
  reynolds_cd,        // reynolds_cd: exponent β of C_d ∝ Re^β
  wind_shear,         // wind_shear: s in 1/m
  wake_asymmetry,     // wake_asymmetry: a
  length,             // length_offset: pivot-to-centre length L in m
  time_scale,         // frame_rate: true time per stated time (f_stated / f_true)
  jet_curvature,      // jet_profile: κ in 1/m² of w exp(−κ h²)
};
inline constexpr int kNumGlobalParams = 11;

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
  P.drag_coefficient = g[0];
  P.terms.added_mass_coeff = g[1];
  P.terms.linear_damping_kg_s = g[2];
  P.terms.coulomb_torque_n_m = g[3];
  P.terms.pivot_stiffness_n_m_rad = g[4];
  P.terms.reynolds_cd_exponent = g[5];
  P.terms.wind_shear_per_m = g[6];
  P.terms.wake_asymmetry = g[7];
  P.length_m = g[8];
  P.terms.jet_curvature_per_m2 = g[10];
  return P;
}

}  // namespace windbob::fit
