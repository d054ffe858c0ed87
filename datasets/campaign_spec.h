#pragma once
// What a synthetic campaign should contain. A default-constructed CampaignSpec is
// the default campaign: L = 0.60 m (string 0.58 m + 20 mm),
// true C_d = 0.50 (not the model's default 0.45, so a fit has something to find),
// a free swing released from rest at 84° with the blower off, and wind runs at
// throttle 20..70 % (1.35..6.7 m/s), 60 s each, ball still for 3 s, blower ramp
// 1 s, mild turbulence (3 % RMS), 1920×1080 at 30 fps, H.264.
//
// A spec file (windbob-synth SPEC.json) holds the same fields; every key is
// optional and keeps the default when absent:
//   {"name", "seed", "scale", "duration_s", "fps", "exposure_frames", "still_s",
//    "ramp_s", "release_s", "camera_roll_deg", "camera_pan_deg", "camera_tilt_deg",
//    "framing": {"distance_m",
//    "pivot_row_px"}, "lens_distortion": {"k1", "k2", "p1", "p2", "k3"}, "write_pivot_px",
//    "sensor_noise", "flicker", "video_start_clock", "apparatus": {"ball_mass_kg",
//    "ball_diameter_m", "string_length_m", "drag_coefficient", "air_density_kg_m3",
//    "air_viscosity_pa_s", "gravity_m_s2"}, "effects": {"ID": value, ...},
//    "encoder": {"crf", "preset", "codec", "rotation_cw_deg", "container",
//    "trim_lead_s", "trim_tail_s"}, "look": {see look.h}, "runs": [{"id", "kind", "throttle_pct",
//    "wind_m_s", "wind_yaw_deg", "theta0_deg", "duration_s", "occlusion", "distractor",
//    "anemometer_unit", "anemometer_clock", "anemometer_noise"}]}
// ("effects" replaces the default set: {} switches turbulence off too.)

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/camera.h"
#include "datasets/effects.h"
#include "datasets/look.h"
#include "datasets/video_encoder.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/json_reader.h"

namespace windbob::synth {

struct RunSpec {
  std::string id;
  campaign::RunKind kind = campaign::RunKind::kWind;
  double throttle_pct = 0;
  double wind_m_s = 0;  // mean wind speed once the blower is up
  // Direction of the mean wind from x (the camera's downwind) towards y (away
  // from the camera), degrees; 0 blows in the swing plane.
  double wind_yaw_deg = 0;
  double theta0_deg = 0;                // free swing: released from rest at this angle
  double duration_s = 0;                // 0: the campaign's duration_s
  bool occlusion = false;               // a hand passes in front of the ball (twice)
  bool distractor = false;              // a second pink ball and a pink note in the scene
  std::string anemometer_unit = "m/s";  // m/s | km/h | mph | ft/min | knots
  bool anemometer_clock = false;        // time column as clock time, not seconds
  double anemometer_noise = 0.02;       // relative noise of one reading (1 σ)
};

struct CampaignSpec {
  std::string name = "windbob-synthetic";  // the store is named after it: no spaces
  uint64_t seed = 1;
  double scale = 1.0;            // 1 → 1920×1080; 0.25 → 480×270
  double duration_s = 60;        // per run unless the run says otherwise
  double fps = 30;               // what the container says (frame_rate shifts the truth)
  double exposure_frames = 0.5;  // exposure as a fraction of the frame interval
  double still_s = 3;            // wind runs: ball at rest before the blower starts
  double ramp_s = 1;             // blower ramp-up
  double release_s = 0.5;        // free swing: held still at θ0 until released
  double camera_roll_deg = 0;    // visible option; angle_offset adds to it
  // An oblique camera: it orbits the pivot by pan about the vertical, then by
  // tilt about the horizontal in-plane axis (camera.h); 0, 0 looks square on.
  double camera_pan_deg = 0, camera_tilt_deg = 0;
  CameraFraming framing;           // camera distance and the pivot's row
  LensDistortion lens_distortion;  // the camera's lens (none by default)
  bool write_pivot_px = true;      // put the true pivot pixel in the manifest
  double sensor_noise = 2.0;       // σ of the sensor noise in Y, 8-bit levels (U, V: 0.6×)
  double flicker = 0.01;           // relative amplitude of the lighting flicker
  std::string video_start_clock = "2026-03-14T10:00:00";  // first run's start

  // The true apparatus: the manifest says string_length_m, the physics uses
  // string + D/2 (+ length_offset) and this drag coefficient.
  campaign::Apparatus apparatus;
  double drag_coefficient = 0.50;

  EffectValues effects = {{"turbulence", 0.03}};
  EncoderOptions encoder;
  // Recorded-style videos: the container (the file's extension: mp4, mov,
  // mkv, webm, avi), and an editor's trim: this much more is recorded before
  // and after each run and hidden by an MP4 edit list (mp4/mov only), so the
  // presented video is the run exactly and the truth is unchanged.
  std::string container = "mp4";
  double trim_lead_s = 0, trim_tail_s = 0;
  Look look;  // the ball's colour, a two-coloured ball, a plain wall
  std::vector<RunSpec> runs = default_runs();

  static std::vector<RunSpec> default_runs();
  int width_px() const;   // even
  int height_px() const;  // even
  double run_duration_s(const RunSpec& run) const {
    return run.duration_s > 0 ? run.duration_s : duration_s;
  }
};

// Reads a spec file's document (see above) on top of the defaults; every error
// names the file and JSON path.
CampaignSpec spec_from_json(const JsonReader& in);
nlohmann::json spec_to_json(const CampaignSpec& spec);
// Throws std::invalid_argument on an impossible spec (duplicate ids, scale <= 0…).
void validate(const CampaignSpec& spec);

}  // namespace windbob::synth
