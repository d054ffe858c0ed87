#include "datasets/effects.h"

#include <stdexcept>

namespace windbob::synth {

const std::vector<EffectInfo>& effect_catalogue() {
  static const std::vector<EffectInfo> all = {
      {"added_mass", "C_a", 0.5, "added-mass coefficient (inertia m + C_a ρ V), buoyancy on"},
      {"linear_damping", "kg/s", 5e-5, "viscous damping F = -b v"},
      {"coulomb_friction", "N m", 3e-5, "pivot friction torque opposing rotation"},
      {"pivot_stiffness", "N m/rad", 3e-4, "torsional stiffness of the taped string, torque -k θ"},
      {"length_offset", "m", 0.01, "true pendulum length = manifest length + value"},
      {"reynolds_cd", "exponent", 0.1, "C_d(Re) = C_d (Re / 1.35e4)^value"},
      {"wind_shear", "1/m", 0.5, "wind grows with height: w (1 + value (z + L))"},
      {"wake_asymmetry", "fraction", 0.1,
       "wind felt swinging downwind x (1 - value), built up over 0.2 m/s (not the model's a)"},
      {"frame_rate", "fraction", -0.01, "true fps = container fps x (1 + value)"},
      {"angle_offset", "deg", 1.0, "camera roll: image vertical is not the true vertical"},
      {"out_of_plane", "deg", 5.0, "wind azimuth out of the camera's plane, towards +y"},
      {"turbulence", "fraction", 0.03, "gust RMS as a fraction of the mean wind"},
      {"drag_curve", "switch", 1.0, "C_d follows the standard sphere curve, equal to C_d at Re of 5 m/s"},
      {"jet_profile", "m", 0.15, "Gaussian jet across the height: w exp(-h^2 / (2 value^2))"},
      {"string_drag", "m", 0.5e-3, "drag on a string of this diameter (C_d 1.2), by its moment"},
  };
  return all;
}

const EffectInfo* find_effect(const std::string& id) {
  for (const EffectInfo& e : effect_catalogue())
    if (id == e.id) return &e;
  return nullptr;
}

void require_known_effect(const std::string& id) {
  if (find_effect(id)) return;
  std::string known;
  for (const EffectInfo& e : effect_catalogue()) known += (known.empty() ? "" : ", ") + std::string(e.id);
  throw std::invalid_argument("unknown effect '" + id + "' (known: " + known + ")");
}

double effect_or(const EffectValues& effects, const std::string& id, double off_value) {
  const auto it = effects.find(id);
  return it == effects.end() ? off_value : it->second;
}

model::ParamsD apply_physics_effects(const model::ParamsD& nominal, const EffectValues& effects) {
  for (const auto& [id, value] : effects) require_known_effect(id);
  model::ParamsD p = nominal;
  model::ExtraTerms<double>& t = p.terms;
  if (effects.count("added_mass")) {
    t.added_mass_coeff = effects.at("added_mass");
    t.buoyancy = true;
  }
  t.linear_damping_kg_s = effect_or(effects, "linear_damping", t.linear_damping_kg_s);
  t.coulomb_torque_n_m = effect_or(effects, "coulomb_friction", t.coulomb_torque_n_m);
  t.pivot_stiffness_n_m_rad = effect_or(effects, "pivot_stiffness", t.pivot_stiffness_n_m_rad);
  t.reynolds_cd_exponent = effect_or(effects, "reynolds_cd", t.reynolds_cd_exponent);
  t.wind_shear_per_m = effect_or(effects, "wind_shear", t.wind_shear_per_m);
  t.wake_asymmetry = effect_or(effects, "wake_asymmetry", t.wake_asymmetry);
  if (effects.count("jet_profile")) {
    const double half_width_m = effects.at("jet_profile");
    if (!(half_width_m > 0)) throw std::invalid_argument("jet_profile: the half-width must be > 0 m");
    t.jet_curvature_per_m2 = 1 / (2 * half_width_m * half_width_m);
  }
  p.length_m += effect_or(effects, "length_offset", 0);
  if (!(p.length_m > 0)) throw std::invalid_argument("length_offset makes the pendulum length <= 0");
  return p;
}

}  // namespace windbob::synth
