#include "datasets/reference_physics.h"

#include <set>
#include <string>

#include <stdexcept>

// The reference's physics as JSON, key = field name (the truth file's "physics").
namespace windbob::reference {
NLOHMANN_JSON_SERIALIZE_ENUM(DragLaw::Kind, {{DragLaw::Kind::kConstant, "constant"},
                                             {DragLaw::Kind::kPowerLaw, "power_law"},
                                             {DragLaw::Kind::kSphereCurve, "sphere_curve"}})
NLOHMANN_JSON_SERIALIZE_ENUM(WindProfile::Kind, {{WindProfile::Kind::kUniform, "uniform"},
                                                 {WindProfile::Kind::kLinear, "linear"},
                                                 {WindProfile::Kind::kGaussian, "gaussian"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DragLaw, kind, exponent, reference_re, scale)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(WindProfile, kind, shear_per_m, half_width_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Physics, mass_kg, diameter_m, length_m, air_density_kg_m3,
                                   air_viscosity_pa_s, gravity_m_s2, drag_coefficient, drag_law,
                                   wind_profile, added_mass_coeff, buoyancy, linear_damping_kg_s,
                                   pivot_friction_torque_n_m, pivot_stiffness_n_m_rad, wake_deficit,
                                   wake_speed_m_s, string_diameter_m, string_drag_coefficient)
}  // namespace windbob::reference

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
  nlohmann::json j = P;
  // Whether the flow's acceleration pushes the ball (it does with added mass).
  j["froude_krylov"] = P.buoyancy || P.added_mass_coeff != 0;
  return j;
}

}  // namespace windbob::synth
