#pragma once
// The hidden effects a synthetic campaign can switch on.
// Identifiers are shared by specs, truth files and `windbob-diagnose`. Each has
// one magnitude with a unit; `--effect ID` alone uses the default magnitude.
// The motion is the reference simulator's (datasets/reference), each physics
// effect a physical term of it (datasets/reference_physics.h); the pipeline's
// candidate of the same id (ExtraTerms) describes the same physics unless noted.
//
//   id                unit / meaning of the value                 default   reference term
//   added_mass        C_a (added-mass coefficient), buoyancy on    0.5       added_mass_coeff,
//   buoyancy
//                     (and the Froude–Krylov force (1 + C_a) ρ V dw/dt while the wind changes,
//                     which the pipeline's candidate lacks)
//   linear_damping    b in kg/s, F = −b ṗ                         5e-5      linear_damping_kg_s
//   coulomb_friction  pivot friction torque in N·m                3e-5 pivot_friction_torque_n_m
//   pivot_stiffness   torsional stiffness k in N·m/rad            3e-4      pivot_stiffness_n_m_rad
//   length_offset     metres: true L = manifest L + value         0.01      length_m
//   reynolds_cd       β in C_d(Re) = C_d (Re / Re₅)^β, Re₅ the    0.1       power-law drag law
//                     ball's Re at 5 m/s (1.35e4 for the default ball)
//   wind_shear        s in 1/m: w(z) = w (1 + s (z + L))          0.5       linear wind profile
//   wake_asymmetry    δ: swinging downwind the ball feels the     0.1       wake_deficit
//                     wind × (1 − δ) (built up over 0.2 m/s); not the pipeline's a, which
//                     scales the drag by (1 − a tanh(ṗ·ŵ / 0.05 m/s)): the magnitudes differ
//   drag_curve        switch (1: on): C_d follows the standard     1         sphere-curve drag law
//                     sphere curve (Clift & Gauvin), scaled to the true C_d at Re₅
//   jet_profile       half-width σ in m of a Gaussian jet centred 0.15      Gaussian wind profile
//                     on the rest height (the pipeline fits κ = 1 / (2σ²))
//   string_drag       string diameter in m (C_d 1.2)              0.5e-3    string_diameter_m
//   frame_rate        fractional error: true fps = nominal (1+ε)  −0.01     generator (timing)
//   angle_offset      camera roll in degrees (image vertical      1.0       generator (camera)
//                     is not the true vertical)
//   out_of_plane      wind azimuth in degrees from x towards y    5.0       generator (wind)
//   turbulence        gust RMS as a fraction of the mean wind     0.03      generator (wind)
//
// The model's effects and their descriptions come from its registry
// (pipeline/model/effect_registry.h); the reference simulator implements each
// on its own. Effects here that the registry lacks (drag_curve, string_drag)
// test what the pipeline does with a shape it cannot fit.
//
// Why these magnitudes: each changes the motion by roughly 1–5 % in the quantity
// it acts on, as a real set-up would — C_a = 0.5 is the potential-flow value for a
// sphere; b, the friction torque and k are a few percent of the air drag (≈ 4e-4
// kg/s at 1 m/s) and of the gravity stiffness m g L ≈ 1.6e-2 N·m/rad; 1 cm is a
// knot plus tape; β = 0.1 is the slope of the sphere drag curve near Re ≈ 1e4;
// 0.5 /m grows the wind 5 % over the 10 cm the ball rises; a blower's gusts are a
// few percent RMS (the default campaign has turbulence = 0.03 switched on); a
// 0.15 m half-width is a blower's jet at ball distance (−20 % wind at 10 cm
// above the axis); 0.5 mm is a sewing thread — not a small effect: in a uniform
// wind its moment is about a quarter of the ball's drag.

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

// The pipeline-facing parameters: `nominal` (what the manifest describes, with
// the true drag coefficient) with every physics effect the pipeline's model also
// has applied (the registry's coefficients, length); the others are left out.
// Truth's motion does not come from these.
model::ParamsD apply_physics_effects(const model::ParamsD& nominal, const EffectValues& effects);

}  // namespace windbob::synth
