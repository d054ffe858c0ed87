#pragma once
// The hidden effects a synthetic campaign can switch on (issue 3, DESIGN §5).
// Identifiers are shared by specs, truth files and `windbob-diagnose`. Each has
// one magnitude with a unit; `--effect ID` alone uses the default magnitude.
//
//   id                unit / meaning of the value                 default   lives in
//   added_mass        C_a (added-mass coefficient), buoyancy on    0.5       ExtraTerms
//   linear_damping    b in kg/s, F = −b ṗ                         5e-5      ExtraTerms
//   coulomb_friction  pivot friction torque in N·m                3e-5      ExtraTerms
//   pivot_stiffness   torsional stiffness k in N·m/rad            3e-4      ExtraTerms
//   length_offset     metres: true L = manifest L + value         0.01      Params::length_m
//   reynolds_cd       β in C_d(Re) = C_d (Re / 1.35e4)^β          0.1       ExtraTerms
//   wind_shear        s in 1/m: w(z) = w (1 + s (z + L))          0.5       ExtraTerms
//   wake_asymmetry    a: drag × (1 − a tanh(ṗ·ŵ / 0.05 m/s))      0.1       ExtraTerms
//   frame_rate        fractional error: true fps = nominal (1+ε)  −0.01     generator (timing)
//   angle_offset      camera roll in degrees (image vertical      1.0       generator (camera)
//                     is not the true vertical)
//   out_of_plane      wind azimuth in degrees from x towards y    5.0       generator (wind)
//   turbulence        gust RMS as a fraction of the mean wind     0.03      generator (wind)
//
// Why these magnitudes: each changes the motion by roughly 1–5 % in the quantity
// it acts on, as a real set-up would — C_a = 0.5 is the potential-flow value for a
// sphere; b, the friction torque and k are a few percent of the air drag (≈ 4e-4
// kg/s at 1 m/s) and of the gravity stiffness m g L ≈ 1.6e-2 N·m/rad; 1 cm is a
// knot plus tape; β = 0.1 is the slope of the sphere drag curve near Re ≈ 1e4;
// 0.5 /m grows the wind 5 % over the 10 cm the ball rises; a blower's gusts are a
// few percent RMS (the default campaign has turbulence = 0.03 switched on).

#include <map>
#include <string>
#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::synth {

struct EffectInfo {
  const char* id;
  const char* unit;
  double default_value;
  const char* meaning;
};

const std::vector<EffectInfo>& effect_catalogue();
// nullptr when `id` is not a known effect.
const EffectInfo* find_effect(const std::string& id);
// Throws std::invalid_argument naming the known ids.
void require_known_effect(const std::string& id);

// Effect id → magnitude. Absent means off; turbulence = 0 means steady wind.
using EffectValues = std::map<std::string, double>;

double effect_or(const EffectValues& effects, const std::string& id, double off_value = 0);

// The true physical parameters: `nominal` (what the manifest describes, with the
// true drag coefficient) with every physics effect applied (ExtraTerms, length).
model::ParamsD apply_physics_effects(const model::ParamsD& nominal, const EffectValues& effects);

}  // namespace windbob::synth
