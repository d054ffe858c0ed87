#pragma once
// The physics a synthetic campaign's truth is made with: the spec's apparatus
// and true drag coefficient, with each physics effect as the reference
// simulator's physical term (datasets/effects.h lists the mapping).

#include <nlohmann/json.hpp>

#include "datasets/campaign_spec.h"
#include "datasets/reference/reference_pendulum.h"

namespace windbob::synth {

// Throws std::invalid_argument for unknown effects, a non-positive length and
// effects that define the same thing twice (reynolds_cd with drag_curve,
// wind_shear with jet_profile).
reference::Physics physics_for(const CampaignSpec& spec);
// `nominal` (apparatus and true C_d) with each physics effect of `effects` as its
// physical term; the generator-level effects (frame_rate, angle_offset,
// out_of_plane, turbulence) are left to the caller. Throws as physics_for.
reference::Physics with_physics_effects(reference::Physics nominal, const EffectValues& effects);

// Every field, with the drag law and profile by name: what truth.json's
// "reference" records.
nlohmann::json physics_to_json(const reference::Physics& physics);

// Wind speed at which the effects' Reynolds numbers are referenced.
inline constexpr double kReferenceWindSpeed_m_s = 5.0;

}  // namespace windbob::synth
