#include "pipeline/diagnose/candidates.h"

#include <algorithm>
#include <set>

namespace windbob::diagnose {

using fit::GlobalParam;

const std::vector<Candidate>& candidate_library() {
  static const std::vector<Candidate> all = {
      {"added_mass", "C_a", CandidateKind::refit, GlobalParam::added_mass_coeff,
       "inertia and weight (period, with buoyancy)"},
      {"linear_damping", "b_kg_s", CandidateKind::refit, GlobalParam::linear_damping,
       "decay at low speed (exponential tail)"},
      {"coulomb_friction", "torque_n_m", CandidateKind::refit, GlobalParam::coulomb_friction,
       "decay at small amplitude (linear tail)"},
      {"pivot_stiffness", "k_n_m_rad", CandidateKind::refit, GlobalParam::pivot_stiffness,
       "restoring torque (shorter period, smaller deflection)"},
      {"length_offset", "delta_length_m", CandidateKind::refit, GlobalParam::length,
       "pendulum length (period)"},
      {"reynolds_cd", "beta", CandidateKind::refit, GlobalParam::reynolds_cd,
       "drag at different speeds (decay vs amplitude and wind)"},
      {"wind_shear", "s_per_m", CandidateKind::refit, GlobalParam::wind_shear,
       "wind felt at large deflection"},
      {"wake_asymmetry", "a", CandidateKind::refit, GlobalParam::wake_asymmetry,
       "drag swinging with vs against the wind"},
      {"frame_rate", "fps_fraction", CandidateKind::refit, GlobalParam::time_scale,
       "every time scale (period and decay alike)"},
      {"out_of_plane", "wind_azimuth_deg", CandidateKind::out_of_plane, GlobalParam::cd,
       "the ball's azimuth φ (apparent size, horizontal track)"},
      {"turbulence", "intensity", CandidateKind::turbulence, GlobalParam::cd,
       "unmodelled low-frequency motion in steady wind"},
  };
  return all;
}

const Candidate* find_candidate(const std::string& effect) {
  for (const Candidate& c : candidate_library())
    if (c.effect == effect) return &c;
  return nullptr;
}

double effect_magnitude(const Candidate& c, double v, const model::ParamsD& manifest) {
  switch (c.global) {
    case GlobalParam::length: return v - manifest.length_m;
    case GlobalParam::time_scale: return 1.0 / v - 1.0;  // true fps = stated (1 + ε)
    default: return v;
  }
}

double effect_magnitude_slope(const Candidate& c, double v) {
  return c.global == GlobalParam::time_scale ? -1.0 / (v * v) : 1.0;
}

std::string separating_experiment(const std::string& a, const std::string& b) {
  const std::set<std::string> s = {a, b};
  auto is = [&](const char* x, const char* y) { return s.count(x) && s.count(y); };
  if (is("added_mass", "length_offset"))
    return "measure the pivot-to-centre length directly (or swing the same ball on a second string "
           "length: a length offset shifts the period by a constant length, added mass by a "
           "constant factor), or swing a heavier ball of the same diameter (added mass shrinks with "
           "ball mass, a length offset does not)";
  if (is("added_mass", "frame_rate") || is("length_offset", "frame_rate"))
    return "film a stopwatch or an LED blinking at a known rate to check the true frame rate "
           "(a frame-rate error scales every time, the pendulum physics only the period)";
  if (is("linear_damping", "coulomb_friction"))
    return "record a long small-amplitude free swing: viscous damping decays exponentially, "
           "pivot friction linearly to a stop";
  if (is("linear_damping", "reynolds_cd") || is("coulomb_friction", "reynolds_cd"))
    return "free swings from several release angles: a Reynolds-dependent C_d changes the decay "
           "with speed, pivot losses with amplitude only";
  if (is("wind_shear", "wake_asymmetry") || is("wind_shear", "reynolds_cd"))
    return "map the blower's wind profile with the anemometer at several heights";
  if (is("pivot_stiffness", "length_offset") || is("pivot_stiffness", "added_mass"))
    return "free swings from small and large release angles: pivot stiffness matters most at "
           "small amplitude relative to gravity's sin θ";
  return "repeat the campaign with a different string length and release angle";
}

}  // namespace windbob::diagnose
