#pragma once
// Model parameters from and to JSON. Keys carry units; absent keys keep the
// defaults of docs/physics.md. Extra terms sit under "terms", keyed by the effect names.

#include <nlohmann/json.hpp>

#include "pipeline/core/json_reader.h"
#include "pipeline/model/parameters.h"

namespace windbob::model {

// Reads {"ball_mass_kg", "ball_diameter_m", "length_m", "air_density_kg_m3",
// "air_viscosity_pa_s", "gravity_m_s2", "drag_coefficient", "terms": {...}}
// on top of `base`.
ParamsD params_from_json(const JsonReader& in, ParamsD base = {});
nlohmann::json params_to_json(const ParamsD& params);

// Reads the ball's and the air's properties and gravity ("ball_mass_kg",
// "ball_diameter_m", "air_density_kg_m3", "air_viscosity_pa_s", "gravity_m_s2"),
// each a positive number, into `p`, which keeps its value where a key is absent.
// The string length is the caller's: its key and meaning differ between files.
void read_ball_and_air(const JsonReader& in, ParamsD* p);

ExtraTerms<double> terms_from_json(const JsonReader& in);
nlohmann::json terms_to_json(const ExtraTerms<double>& terms);

}  // namespace windbob::model
