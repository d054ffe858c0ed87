#include "datasets/effects.h"

#include <stdexcept>
#include <string_view>

#include "pipeline/model/effect_registry.h"

namespace windbob::synth {

const std::vector<EffectInfo>& effect_catalogue() {
  static const std::vector<EffectInfo> all = [] {
    std::vector<EffectInfo> out;
    // The model's effects, as the registry describes them; the reference
    // simulator implements each of them on its own (datasets/reference).
    for (const model::EffectInfo& e : model::effect_infos()) {
      // The reference's wake is a wind deficit, not the model's drag factor.
      const bool wake = std::string_view(e.text.id) == "wake_asymmetry";
      out.push_back({e.text.id, e.text.unit, e.synth_default,
                     wake ? "wind felt swinging downwind x (1 - value), built up over 0.2 m/s "
                            "(not the model's a)"
                          : e.text.meaning});
    }
    // What only the generator does, or the model has no term for (yet: an
    // effect the registry gains is described by the registry).
    const std::vector<EffectInfo> generator = {
        {"length_offset", "m", 0.01, "true pendulum length = manifest length + value"},
        {"frame_rate", "fraction", -0.01, "true fps = container fps x (1 + value)"},
        {"angle_offset", "deg", 1.0, "camera roll: image vertical is not the true vertical"},
        {"out_of_plane", "deg", 5.0, "wind azimuth out of the camera's plane, towards +y"},
        {"turbulence", "fraction", 0.03, "gust RMS as a fraction of the mean wind"},
        {"drag_curve", "switch", 1.0,
         "C_d follows the standard sphere curve, equal to C_d at Re of 5 m/s"},
        {"string_drag", "m", 0.5e-3, "drag on a string of this diameter (C_d 1.2), by its moment"},
    };
    for (const EffectInfo& e : generator)
      if (model::find_effect_index(e.id) < 0) out.push_back(e);
    return out;
  }();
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
  for (const EffectInfo& e : effect_catalogue())
    known += (known.empty() ? "" : ", ") + std::string(e.id);
  throw std::invalid_argument("unknown effect '" + id + "' (known: " + known + ")");
}

double effect_or(const EffectValues& effects, const std::string& id, double off_value) {
  const auto it = effects.find(id);
  return it == effects.end() ? off_value : it->second;
}

model::ParamsD apply_physics_effects(const model::ParamsD& nominal, const EffectValues& effects) {
  for (const auto& [id, value] : effects) require_known_effect(id);
  model::ParamsD p = nominal;
  for (int e = 0; e < model::kNumEffects; ++e) {
    const model::EffectInfo& info = model::effect_infos()[e];
    const auto it = effects.find(info.text.id);
    if (it == effects.end()) continue;
    p.terms[e] = model::effect_coefficient_of(info, it->second);
    if (e == model::effect_index<model::AddedMass>()) p.terms.buoyancy = true;
  }
  p.length_m += effect_or(effects, "length_offset", 0);
  if (!(p.length_m > 0))
    throw std::invalid_argument("length_offset makes the pendulum length <= 0");
  return p;
}

}  // namespace windbob::synth
