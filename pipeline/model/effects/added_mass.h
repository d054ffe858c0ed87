#pragma once
// Added mass: the air the ball drags along accelerates with it (C_a = ½ for a
// sphere in potential flow), and the air it displaces buoys it up.

#include "pipeline/model/effect.h"

namespace windbob::model {

struct AddedMass {
  static constexpr EffectInfo info{
      .id = "added_mass",
      .param = "added_mass_coeff",
      .magnitude = "C_a",
      .unit = "C_a",
      .acts_on = "inertia and weight (period, with buoyancy)",
      .meaning = "added-mass coefficient (inertia m + C_a ρ V), buoyancy on",
      .synth_default = 0.5,
      .domain_min = 0,
      .domain_reason = "a negative added mass does not exist",
      .fit_start = 1e-3,
      .fit_min = -20,
      .fit_max = 20,
  };
  // Buoyancy is switched on with added mass (terms.buoyancy), in the fit and
  // the generator alike: both come from the same displaced air.
  static constexpr bool switches_buoyancy = true;

  template <typename P, typename T>
  static T inertial_mass_kg(const P& p, const T& c) {
    return c * p.air_density_kg_m3 * p.volume_m3();
  }
};

}  // namespace windbob::model
