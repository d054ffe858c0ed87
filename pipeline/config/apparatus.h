#pragma once
// Model parameters of a campaign from its manifest's "apparatus" object
// (docs/manifest.md): ball mass and diameter, the free string length as measured
// (L adds the ball's radius), air density and viscosity, gravity.

#include <string>

#include "pipeline/model/parameters.h"

namespace windbob::campaign {

// `manifest_json` is the manifest's text, `manifest_path` names it in errors
// (windbob::InputError with the JSON path).
model::ParamsD params_from_manifest(const std::string& manifest_json,
                                    const std::string& manifest_path);

}  // namespace windbob::campaign
