#include "pipeline/model/params_json.h"

#include <utility>

namespace windbob::model {

namespace {

// The ball's and the air's properties and gravity by their JSON keys, read and
// written alike.
constexpr std::pair<const char*, double ParamsD::*> kBallAndAir[] = {
    {"ball_mass_kg", &ParamsD::ball_mass_kg},
    {"ball_diameter_m", &ParamsD::ball_diameter_m},
    {"air_density_kg_m3", &ParamsD::air_density_kg_m3},
    {"air_viscosity_pa_s", &ParamsD::air_viscosity_pa_s},
    {"gravity_m_s2", &ParamsD::gravity_m_s2},
};

}  // namespace

void read_ball_and_air(const JsonReader& in, ParamsD* p) {
  for (const auto& [key, member] : kBallAndAir) p->*member = in.positive_or(key, p->*member);
}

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
  read_ball_and_air(in, &p);
  p.length_m = in.positive_or("length_m", p.length_m);
  p.drag_coefficient = in.number_or("drag_coefficient", p.drag_coefficient);
  if (p.drag_coefficient < 0) in.fail("drag_coefficient", "expected a number >= 0");
  if (in.has("terms")) p.terms = terms_from_json(in.child("terms"));
  return p;
}

nlohmann::json params_to_json(const ParamsD& p) {
  nlohmann::json j = {{"length_m", p.length_m},
                      {"drag_coefficient", p.drag_coefficient},
                      {"terms", terms_to_json(p.terms)}};
  for (const auto& [key, member] : kBallAndAir) j[key] = p.*member;
  return j;
}

}  // namespace windbob::model
