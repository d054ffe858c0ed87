#pragma once
// The accuracy of a store against a synthetic campaign's truth (truth.json of
// windbob-synth): per run, the RMS of θ − truth θ_xz over frames where both
// exist, detection coverage of the visible frames, detections on occluded
// frames and the pivot error; per campaign the fitted C_d and each wind run's
// EKF mean over its summary window. What the bench prints, and the targets the
// accuracy tests assert.

#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/database.h"

namespace windbob::testing {

struct RunAccuracy {
  std::string run_id, kind;
  // frames_visible: truth frames not occluded, whether or not the store has a row.
  int frames = 0, frames_visible = 0, frames_with_theta = 0, theta_on_occluded = 0;
  int frames_occluded = 0;  // truth frames the hand covers
  double theta_rms_deg = 0, theta_max_deg = 0;
  double pivot_error_px = 0;
};

std::vector<RunAccuracy> angle_accuracy(const store::Database& db, const std::string& truth_json);

struct EkfAccuracy {
  std::string run_id;
  std::optional<double> ekf_mean_m_s;  // nullopt: no EKF summary stored
  double window_s = 0;
  double truth_mean_m_s = 0;  // truth's wind_speed_last10s_mean_m_s
};
struct WindAccuracy {
  std::optional<double> cd_fitted;  // nullopt: no base fit stored
  double cd_true = 0;
  std::vector<EkfAccuracy> runs;  // every wind run of the truth
};

WindAccuracy wind_accuracy(const store::Database& db, const std::string& truth_json);

// The project's targets at 1080p.
struct Targets {
  double wind_theta_rms_deg = 0.02;
  double free_theta_rms_deg = 0.05;
  double min_detected_fraction = 0.995;  // of visible frames
  double max_pivot_error_px = 1.0;
  // C_d's promise is 1 %, and the fit's own error is below 0.1 %; the check
  // sits at half the promise so that a 1 % error in either direction is caught
  // whatever sign the fit's own small error has.
  double max_cd_rel_error = 0.005;
  double max_ekf_rel_error = 0.01;  // last-10 s mean against the true last-10 s mean
};

struct TargetCheck {
  std::string what;     // e.g. "t40 theta rms"
  double measured = 0;  // NaN when nothing was measured (a miss)
  std::string target;   // e.g. "<= 0.02 deg"
  bool met = false;
};

// One check per target and run. `wind` absent: the angle targets only.
std::vector<TargetCheck> check_targets(const std::vector<RunAccuracy>& angles,
                                       const WindAccuracy* wind, const Targets& targets = {});

}  // namespace windbob::testing
