#include "pipeline/config/apparatus.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"

namespace windbob::campaign {

model::ParamsD params_from_manifest(const std::string& text, const std::string& path) {
  const nlohmann::json j = JsonReader::parse_text(text, path);
  const JsonReader root(j, path);
  model::ParamsD P;
  if (!root.has("apparatus")) return P;
  const JsonReader a = root.child("apparatus");
  a.require_object();
  P.ball_mass_kg = a.positive_or("ball_mass_kg", P.ball_mass_kg);
  P.ball_diameter_m = a.positive_or("ball_diameter_m", P.ball_diameter_m);
  P.air_density_kg_m3 = a.positive_or("air_density_kg_m3", P.air_density_kg_m3);
  P.air_viscosity_pa_s = a.positive_or("air_viscosity_pa_s", P.air_viscosity_pa_s);
  P.gravity_m_s2 = a.positive_or("gravity_m_s2", P.gravity_m_s2);
  // The string as measured runs from the pivot to the ball's surface.
  P.length_m = a.positive_or("string_length_m", P.length_m - P.radius_m()) + P.radius_m();
  return P;
}

}  // namespace windbob::campaign
