#include "pipeline/model/params_json.h"

namespace windbob::model {

ExtraTerms<double> terms_from_json(const JsonReader& in) {
  in.require_object();
  static const char* known[] = {"added_mass_coeff",      "buoyancy",
                                "linear_damping_kg_s",   "coulomb_torque_n_m",
                                "pivot_stiffness_n_m_rad", "reynolds_cd_exponent",
                                "wind_shear_per_m",      "wake_asymmetry",
                                "jet_curvature_per_m2"};
  for (const auto& [key, value] : in.node().items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) in.fail(key, "unknown model term");
  }
  ExtraTerms<double> t;
  t.added_mass_coeff = in.number_or("added_mass_coeff", 0);
  t.buoyancy = in.boolean_or("buoyancy", false);
  t.linear_damping_kg_s = in.number_or("linear_damping_kg_s", 0);
  t.coulomb_torque_n_m = in.number_or("coulomb_torque_n_m", 0);
  t.pivot_stiffness_n_m_rad = in.number_or("pivot_stiffness_n_m_rad", 0);
  t.reynolds_cd_exponent = in.number_or("reynolds_cd_exponent", 0);
  t.wind_shear_per_m = in.number_or("wind_shear_per_m", 0);
  t.jet_curvature_per_m2 = in.number_or("jet_curvature_per_m2", 0);
  t.wake_asymmetry = in.number_or("wake_asymmetry", 0);
  return t;
}

nlohmann::json terms_to_json(const ExtraTerms<double>& t) {
  return {{"added_mass_coeff", t.added_mass_coeff},
          {"buoyancy", t.buoyancy},
          {"linear_damping_kg_s", t.linear_damping_kg_s},
          {"coulomb_torque_n_m", t.coulomb_torque_n_m},
          {"pivot_stiffness_n_m_rad", t.pivot_stiffness_n_m_rad},
          {"reynolds_cd_exponent", t.reynolds_cd_exponent},
          {"wind_shear_per_m", t.wind_shear_per_m},
          {"jet_curvature_per_m2", t.jet_curvature_per_m2},
          {"wake_asymmetry", t.wake_asymmetry}};
}

ParamsD params_from_json(const JsonReader& in, ParamsD p) {
  in.require_object();
  p.ball_mass_kg = in.positive_or("ball_mass_kg", p.ball_mass_kg);
  p.ball_diameter_m = in.positive_or("ball_diameter_m", p.ball_diameter_m);
  p.length_m = in.positive_or("length_m", p.length_m);
  p.air_density_kg_m3 = in.positive_or("air_density_kg_m3", p.air_density_kg_m3);
  p.air_viscosity_pa_s = in.positive_or("air_viscosity_pa_s", p.air_viscosity_pa_s);
  p.gravity_m_s2 = in.positive_or("gravity_m_s2", p.gravity_m_s2);
  p.drag_coefficient = in.number_or("drag_coefficient", p.drag_coefficient);
  if (p.drag_coefficient < 0) in.fail("drag_coefficient", "expected a number >= 0");
  if (in.has("terms")) p.terms = terms_from_json(in.child("terms"));
  return p;
}

nlohmann::json params_to_json(const ParamsD& p) {
  return {{"ball_mass_kg", p.ball_mass_kg},
          {"ball_diameter_m", p.ball_diameter_m},
          {"length_m", p.length_m},
          {"air_density_kg_m3", p.air_density_kg_m3},
          {"air_viscosity_pa_s", p.air_viscosity_pa_s},
          {"gravity_m_s2", p.gravity_m_s2},
          {"drag_coefficient", p.drag_coefficient},
          {"terms", terms_to_json(p.terms)}};
}

}  // namespace windbob::model
