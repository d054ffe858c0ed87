#pragma once
// Named setups for a campaign spec (windbob-synth --profile NAME), applied on
// top of the spec file (or the defaults) and before the other command-line options.
//   long_pendulum  what people film at home: a 50 g, 65 mm bob on a 1.7 m
//                  pendulum (string 1.6675 m + D/2), a free swing of ±10°, the
//                  camera 2.57 m away so that the pivot sits 400 px (at 1080p)
//                  above the frame and the ball at rest near row 700

#include <string>
#include <vector>

#include "datasets/campaign_spec.h"

namespace windbob::synth {

std::vector<std::string> profile_names();
// Throws std::invalid_argument naming the known profiles for an unknown one.
void apply_profile(CampaignSpec& spec, const std::string& name);

}  // namespace windbob::synth
