#pragma once
// A small synthetic campaign written straight into a store through the store's
// calls, with the model's simulation as truth: what the report tests draw from
// until (and besides) a campaign run through the video stages.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::reports::testing {

struct TestCampaign {
  bool free_swing = true;
  std::vector<double> throttles_pct = {20, 40, 60};
  bool kinematics = true;  // false: detections only (kinematics not run)
  double duration_s = 14;  // ≥ 10 s so the last-10-s window exists
  double fps = 30;
  double wind_start_s = 2.0;  // blower ramp start and duration
  double wind_ramp_s = 1.0;
  double pixel_noise_px = 0.2;
  double theta_noise_rad = 5e-4;
  int lost_every_n_frames = 97;  // a frame without a ball every n (0: none)
  std::uint32_t seed = 7;
  // Run windbob-fit, windbob-estimate and windbob-summarize (their pipeline
  // functions) over the store, as `windbob run` would after the video stages.
  bool run_model_stages = true;
  model::ParamsD truth;  // L = 0.60 m: string 0.58 m + radius
};

// The true wind of a throttle setting (the paper's span: 20 % → 1.35 m/s,
// 70 % → 6.7 m/s, linear between).
double true_wind_m_s(double throttle_pct);

// Pixel geometry of the synthetic camera.
inline constexpr double kPivotX_px = 960, kPivotY_px = 92, kPixelsPerM = 1000;

// Creates `path` (which must not exist) and fills campaign, run, frame,
// detection, reference, kinematics, kinematics_filter and stage_run; then,
// when asked, fit, estimate, anemometer, summary and calibration through the
// stages themselves.
void build_test_store(const std::string& path, const TestCampaign& spec = {});

}  // namespace windbob::reports::testing
