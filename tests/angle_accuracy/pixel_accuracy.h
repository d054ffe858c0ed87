#pragma once
// The tracker alone against a synthetic campaign's truth (truth.json of
// windbob-synth): per run, detections against the true mid-exposure centre
// (cx_px, cy_px) — coverage of visible frames, detections on occluded frames,
// centre error split along the swing (tangential) and towards the pivot
// (radial), and the angle of the centre about the true pivot against the angle
// of the true centre ("pixel angle": what the tracker can be judged by; the
// rest of θ's error is kinematics' perspective work).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/store/detections.h"

namespace windbob::testing {

struct PixelAccuracy {
  std::string run_id, kind;
  int visible = 0, found = 0, occluded = 0, found_on_occluded = 0;
  double centre_rms_px = 0, centre_max_px = 0;
  double tangential_mean_px = 0, radial_mean_px = 0;  // radial > 0: away from the pivot
  double radius_mean_err_px = 0;
  double angle_rms_deg = 0, angle_max_deg = 0;  // about the true pivot
  // Worst visible frames missed (up to 8) and their statuses.
  std::vector<std::pair<std::int64_t, std::string>> missed;
};

// One run: detections (indexed by frame) against the run's truth object (an
// element of truth.json's "runs"); pivot, width and height from its "camera".
PixelAccuracy pixel_accuracy(const std::vector<store::Detection>& detections,
                             const nlohmann::json& run, const nlohmann::json& camera);

}  // namespace windbob::testing
