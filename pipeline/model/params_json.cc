#include "pipeline/model/params_json.h"

namespace windbob::model {

ExtraTerms<double> terms_from_json(const JsonReader& in) {
  in.require_object();
  for (const auto& [key, value] : in.node().items())
    if (key != "buoyancy" && find_effect_param(key) < 0) in.fail(key, "unknown model term");
  ExtraTerms<double> t;
  for (int i = 0; i < kNumEffects; ++i) t[i] = in.number_or(effect_infos()[i].text.param, 0);
  t.buoyancy = in.boolean_or("buoyancy", false);
  return t;
}

nlohmann::json terms_to_json(const ExtraTerms<double>& t) {
  nlohmann::json j = {{"buoyancy", t.buoyancy}};
  for (int i = 0; i < kNumEffects; ++i) j[effect_infos()[i].text.param] = t[i];
  return j;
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
