#pragma once
// The video → angles accuracy of a store against a synthetic campaign's truth
// (truth.json of windbob-synth): per run, the RMS of θ − truth θ_xz over frames
// where both exist, detection coverage, and the pivot error. What the bench
// prints and the end-to-end test asserts.

#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::testing {

struct RunAccuracy {
  std::string run_id, kind;
  int frames = 0, frames_visible = 0, frames_with_theta = 0, theta_on_occluded = 0;
  double theta_rms_deg = 0, theta_max_deg = 0;
  double pivot_error_px = 0;
};

std::vector<RunAccuracy> angle_accuracy(const store::Database& db, const std::string& truth_json);

}  // namespace windbob::testing
