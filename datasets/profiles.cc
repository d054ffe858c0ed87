#include "datasets/profiles.h"

#include <stdexcept>

namespace windbob::synth {

std::vector<std::string> profile_names() { return {"long_pendulum"}; }

void apply_profile(CampaignSpec& spec, const std::string& name) {
  if (name == "long_pendulum") {
    spec.apparatus.ball_mass_kg = 0.050;
    spec.apparatus.ball_diameter_m = 0.065;
    spec.apparatus.string_length_m = 1.7 - 0.065 / 2;
    spec.framing.distance_m = 2.57;
    spec.framing.pivot_row_px = -400;
    for (RunSpec& r : spec.runs)
      if (r.kind == campaign::RunKind::kFreeSwing) r.theta0_deg = 10;
    return;
  }
  std::string known;
  for (const auto& n : profile_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown profile '" + name + "' (known: " + known + ")");
}

}  // namespace windbob::synth
