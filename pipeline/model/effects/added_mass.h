#pragma once
// Added mass: the air the ball drags along accelerates with it (C_a = ½ for a
// sphere in potential flow), and the air it displaces buoys it up.

#include "pipeline/model/effect.h"

namespace windbob::model {

struct AddedMass {
  // Buoyancy is switched on with added mass (terms.buoyancy), in the fit and
  // the generator alike: both come from the same displaced air.
  static constexpr bool switches_buoyancy = true;

  static constexpr EffectInfo info{
      .text = {"added_mass", "added_mass_coeff", "C_a", "C_a",
               "inertia and weight (period, with buoyancy)",
               "added-mass coefficient (inertia m + C_a ρ V), buoyancy on"},
      .synth_default = 0.5,
      .domain = non_negative("a negative added mass does not exist"),
      .fit = {.start = 1e-3, .min = -20, .max = 20},
  };

  template <typename P, typename T>
  static T inertial_mass_kg(const P& p, const T& c) {
    return c * p.air_density_kg_m3 * p.volume_m3();
  }
};

}  // namespace windbob::model
