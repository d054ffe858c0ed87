#pragma once
// windbob_datasets: synthetic campaigns with known truth.
//
//   windbob::synth::CampaignSpec spec;          // the default campaign
//   spec.scale = 0.25; spec.duration_s = 8;     // small and short, for a test
//   spec.effects["added_mass"] = 0.5;           // a hidden effect
//   auto out = windbob::synth::generate_campaign(spec, "/tmp/c");
//   // out.manifest → /tmp/c/manifest.json, out.truth → /tmp/c/truth.json
//
// Output folder: manifest.json (the pipeline's input, pipeline/campaign), one
// H.264 MP4 per run (<id>.mp4), one anemometer log per wind run
// (<id>_anemometer.csv), truth.json (README "## windbob-synth" lists its keys).
// The motion is the reference simulator's (datasets/reference, which shares no
// code with pipeline/model), with the physics of datasets/reference_physics.h;
// the effects frame_rate, angle_offset, out_of_plane and turbulence live here.
// Deterministic for a seed (videos byte-identical given the same x264 build and
// thread count; the truth always).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "datasets/anemometer_log.h"
#include "datasets/blower_wind.h"
#include "datasets/camera.h"
#include "datasets/campaign_spec.h"
#include "datasets/frame_renderer.h"
#include "pipeline/model/simulator.h"

namespace windbob::synth {

// Truth at one frame, at the middle of its exposure.
struct FrameTruth {
  double t_s = 0;           // true time since frame 0's mid-exposure
  double theta_rad = 0;     // polar angle from the downward vertical (≥ 0)
  double phi_rad = 0;       // azimuth from x (downwind) towards y
  double theta_xz_rad = 0;  // signed angle in the camera's plane, atan2(x, −z)
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();              // ball centre, pivot frame
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();        // projected centre, through the lens
  Eigen::Vector2d ideal_centre_px = Eigen::Vector2d::Zero();  // the same without the lens
  double radius_px = 0;                       // the drawn disc's (camera.h, drawn_radius_px)
  double occluded_fraction = 0;               // of the ball's image covered by the hand
  bool occluded = false;                      // occluded_fraction ≥ 0.3
  std::vector<Eigen::Vector3d> exposure_p_m;  // sub-exposure positions (not in JSON)
};

struct OcclusionEvent {
  double start_s = 0, end_s = 0;  // the hand is in the frame
  double x_px = 0, y_px = 0;      // where the palm pauses: over the ball
};

struct RunTruth {
  RunSpec spec;
  double duration_s = 0;
  double nominal_fps = 0, true_fps = 0, exposure_s = 0;
  double release_s = 0;  // free swing: released at this time
  double wind_start_s = 0, wind_ramp_s = 0;
  Eigen::Vector2d wind_m_s = Eigen::Vector2d::Zero();  // steady mean vector
  WindStats last_10s;                                  // of the true wind over the last 10 s
  double turbulence_rms_m_s = 0;                       // gust RMS (along-wind std) once ramped up
  double equilibrium_theta_rad = 0;  // planar equilibrium for |wind_m_s| (reference)
  model::SlackReport slack;          // from the reference: slack_steps counts samples
  std::vector<FrameTruth> frames;
  std::vector<OcclusionEvent> occlusions;
  std::vector<AnemometerReading> anemometer;  // empty for a free swing
  std::string video_start_clock;
  std::string video, anemometer_log;  // file names inside the output folder
};

// The pipeline-facing parameters of a campaign (truth.json's "params" and
// "nominal_params"); the motion itself uses physics_for(spec).
model::ParamsD nominal_params(const CampaignSpec& spec);  // what the manifest implies + true C_d
model::ParamsD true_params(const CampaignSpec& spec);     // with the effects the model also has
PinholeCamera campaign_camera(const CampaignSpec& spec);  // roll = camera_roll_deg + angle_offset
uint64_t run_seed(const CampaignSpec& spec, size_t run_index);
BlowerWind run_wind(const CampaignSpec& spec, size_t run_index);
// Simulates run `run_index`: per-frame truth (without occlusion, which needs the
// hand's rendering), the wind statistics and the anemometer readings.
RunTruth simulate_run(const CampaignSpec& spec, size_t run_index);

struct GenerateOptions {
  int jobs = 0;  // runs rendered in parallel; 0: one per two hardware threads, ≥ 1
  // Called after each finished run (from worker threads, serialised).
  std::function<void(const RunTruth&, double seconds)> on_run_done;
};

struct GeneratedCampaign {
  std::string out_dir, manifest, truth;
  std::vector<std::string> videos, anemometer_logs;  // full paths, in run order
  std::vector<RunTruth> runs;
  double seconds = 0;  // wall-clock time taken
};

// What moves in frame k of a simulated run, in pixels (the renderer's input).
FrameContent frame_content(const CampaignSpec& spec, const PinholeCamera& camera,
                           const RunTruth& truth, size_t frame_index);

// Renders run `run_index` into out_dir (video and anemometer log) and returns
// its truth, occlusion included.
RunTruth render_run(const CampaignSpec& spec, size_t run_index, const std::string& out_dir);

// Everything: videos, logs, then truth.json and manifest.json (written last, so a
// folder with a manifest is complete). Creates out_dir. Throws on bad specs
// (std::invalid_argument) and I/O failures (std::runtime_error).
GeneratedCampaign generate_campaign(const CampaignSpec& spec, const std::string& out_dir,
                                    const GenerateOptions& options = {});

// The campaign manifest for these runs (paths relative to out_dir's files).
campaign::Manifest campaign_manifest(const CampaignSpec& spec, const std::vector<RunTruth>& runs,
                                     const std::string& out_dir);
nlohmann::json truth_to_json(const CampaignSpec& spec, const std::vector<RunTruth>& runs);

}  // namespace windbob::synth
