#include "pipeline/config/apparatus.h"

#include <nlohmann/json.hpp>

#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"
#include "pipeline/model/params_json.h"

namespace windbob::campaign {

model::ParamsD params_from_manifest(const std::string& text, const std::string& path) {
  const nlohmann::json j = JsonReader::parse_text(text, path);
  const JsonReader root(j, path);
  model::ParamsD P;
  if (!root.has("apparatus")) return P;
  const JsonReader a = root.child("apparatus");
  a.require_object();
  model::read_ball_and_air(a, &P);
  // The string as measured runs from the pivot to the ball's surface.
  P.length_m = a.positive_or("string_length_m", P.length_m - P.radius_m()) + P.radius_m();
  return P;
}

}  // namespace windbob::campaign
