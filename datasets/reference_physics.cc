#include "datasets/reference_physics.h"

#include <set>
#include <string>

#include <stdexcept>

namespace windbob::synth {

reference::Physics physics_for(const CampaignSpec& spec) {
  const campaign::Apparatus& a = spec.apparatus;
  reference::Physics P;
  P.mass_kg = a.ball_mass_kg;
  P.diameter_m = a.ball_diameter_m;
  P.length_m = a.length_m();
  P.air_density_kg_m3 = a.air_density_kg_m3;
  P.air_viscosity_pa_s = a.air_viscosity_pa_s;
  P.gravity_m_s2 = a.gravity_m_s2;
  P.drag_coefficient = spec.drag_coefficient;
  return with_physics_effects(P, spec.effects);
}

reference::Physics with_physics_effects(reference::Physics P, const EffectValues& fx) {
  // What this simulator implements on its own. An effect registered in the
  // model but not here would leave the truth without it: refuse it.
  static const std::set<std::string> implemented = {
      "added_mass",  "linear_damping", "coulomb_friction", "pivot_stiffness", "length_offset",
      "reynolds_cd", "wind_shear",     "wake_asymmetry",   "drag_curve",      "jet_profile",
      "string_drag", "frame_rate",     "angle_offset",     "out_of_plane",    "turbulence"};
  for (const auto& [id, value] : fx) {
    require_known_effect(id);
    if (!implemented.count(id))
      throw std::invalid_argument("effect '" + id +
                                  "' has no implementation in the reference simulator "
                                  "(datasets/reference) to make its truth with");
  }
  P.length_m += effect_or(fx, "length_offset", 0);
  if (!(P.length_m > 0))
    throw std::invalid_argument("length_offset makes the pendulum length <= 0");
  const double re_ref = reference::reynolds_number(P, kReferenceWindSpeed_m_s);

  if (fx.count("reynolds_cd") && fx.count("drag_curve"))
    throw std::invalid_argument("effects reynolds_cd and drag_curve both define C_d(Re): use one");
  if (fx.count("reynolds_cd")) {
    P.drag_law.kind = reference::DragLaw::Kind::kPowerLaw;
    P.drag_law.exponent = fx.at("reynolds_cd");
    P.drag_law.reference_re = re_ref;
  }
  if (effect_or(fx, "drag_curve") != 0) {
    // Scaled so the true C_d still holds at the reference speed.
    P.drag_law.kind = reference::DragLaw::Kind::kSphereCurve;
    P.drag_law.scale = P.drag_coefficient / reference::sphere_drag_curve(re_ref);
  }

  if (fx.count("wind_shear") && fx.count("jet_profile"))
    throw std::invalid_argument(
        "effects wind_shear and jet_profile both define the wind profile: use one");
  if (fx.count("wind_shear")) {
    P.wind_profile.kind = reference::WindProfile::Kind::kLinear;
    P.wind_profile.shear_per_m = fx.at("wind_shear");
  }
  if (fx.count("jet_profile")) {
    if (!(fx.at("jet_profile") > 0))
      throw std::invalid_argument("jet_profile: the half-width must be > 0 m");
    P.wind_profile.kind = reference::WindProfile::Kind::kGaussian;
    P.wind_profile.half_width_m = fx.at("jet_profile");
  }

  if (fx.count("added_mass")) {
    P.added_mass_coeff = fx.at("added_mass");
    P.buoyancy = true;
  }
  P.linear_damping_kg_s = effect_or(fx, "linear_damping");
  P.pivot_friction_torque_n_m = effect_or(fx, "coulomb_friction");
  P.pivot_stiffness_n_m_rad = effect_or(fx, "pivot_stiffness");
  P.wake_deficit = effect_or(fx, "wake_asymmetry");
  if (fx.count("string_drag")) {
    if (!(fx.at("string_drag") > 0))
      throw std::invalid_argument("string_drag: the diameter must be > 0 m");
    P.string_diameter_m = fx.at("string_drag");
  }
  return P;
}

nlohmann::json physics_to_json(const reference::Physics& P) {
  using DK = reference::DragLaw::Kind;
  using PK = reference::WindProfile::Kind;
  const char* law = P.drag_law.kind == DK::kConstant   ? "constant"
                    : P.drag_law.kind == DK::kPowerLaw ? "power_law"
                                                       : "sphere_curve";
  const char* profile = P.wind_profile.kind == PK::kUniform  ? "uniform"
                        : P.wind_profile.kind == PK::kLinear ? "linear"
                                                             : "gaussian";
  return {{"mass_kg", P.mass_kg},
          {"diameter_m", P.diameter_m},
          {"length_m", P.length_m},
          {"air_density_kg_m3", P.air_density_kg_m3},
          {"air_viscosity_pa_s", P.air_viscosity_pa_s},
          {"gravity_m_s2", P.gravity_m_s2},
          {"drag_coefficient", P.drag_coefficient},
          {"drag_law",
           {{"kind", law},
            {"exponent", P.drag_law.exponent},
            {"reference_re", P.drag_law.reference_re},
            {"scale", P.drag_law.scale}}},
          {"wind_profile",
           {{"kind", profile},
            {"shear_per_m", P.wind_profile.shear_per_m},
            {"half_width_m", P.wind_profile.half_width_m}}},
          {"added_mass_coeff", P.added_mass_coeff},
          {"buoyancy", P.buoyancy},
          {"froude_krylov", P.buoyancy || P.added_mass_coeff != 0},
          {"linear_damping_kg_s", P.linear_damping_kg_s},
          {"pivot_friction_torque_n_m", P.pivot_friction_torque_n_m},
          {"pivot_stiffness_n_m_rad", P.pivot_stiffness_n_m_rad},
          {"wake_deficit", P.wake_deficit},
          {"wake_speed_m_s", P.wake_speed_m_s},
          {"string_diameter_m", P.string_diameter_m},
          {"string_drag_coefficient", P.string_drag_coefficient}};
}

}  // namespace windbob::synth
