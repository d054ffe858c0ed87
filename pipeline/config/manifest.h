#pragma once
// The campaign manifest (docs/manifest.md): what the whole pipeline reads. A campaign is
// one apparatus filmed by one camera over several runs (a free swing and wind runs
// at blower throttle settings), each with its video and optionally an anemometer
// log or a single reading.
//
// read_manifest() validates everything: every error is a windbob::InputError
// naming the file, the JSON path (e.g. /runs/2/throttle_pct) and what was
// expected; unknown keys are errors too (a typo must not silently become a
// default). Paths in the file are relative to the manifest's folder; the Manifest
// holds them resolved (manifest folder / path), and write_manifest() writes them
// back relative to the folder it writes into. Every key is documented in
// schema/manifest.schema.json and README.md ("## Manifest").

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/config/calibration_file.h"
#include "pipeline/model/parameters.h"

namespace windbob::campaign {

enum class RunKind { kFreeSwing, kWind };
const char* run_kind_name(RunKind kind);  // "free_swing" | "wind"

struct Apparatus {
  double ball_mass_kg = 0.0027;
  double ball_diameter_m = 0.040;
  // Free string from the pivot to the ball's surface, as a user measures it
  // (required in the file). The pendulum length L adds the ball's radius.
  double string_length_m = 0.58;
  double air_density_kg_m3 = 1.225;
  double air_viscosity_pa_s = 1.81e-5;
  double gravity_m_s2 = 9.81;
  // How well the user knows what they measured (1σ; absent = the defaults
  // below). The discrepancy workflow holds a fitted length offset to these.
  std::optional<double> string_length_uncertainty_m, ball_mass_uncertainty_kg,
      ball_diameter_uncertainty_m;
  // A tape measure from the pivot to the ball's surface: ±2 mm.
  static constexpr double kDefaultStringLengthUncertaintyM = 0.002;
  // A regulation 40 mm ball weighs 2.67–2.77 g: ±0.05 g unweighed.
  static constexpr double kDefaultBallMassUncertaintyKg = 5e-5;
  // Regulation balls are 40.0–40.6 mm across: ±0.5 mm.
  static constexpr double kDefaultBallDiameterUncertaintyM = 5e-4;

  double length_m() const { return string_length_m + 0.5 * ball_diameter_m; }
  double string_length_sigma_m() const {
    return string_length_uncertainty_m.value_or(kDefaultStringLengthUncertaintyM);
  }
  double ball_mass_sigma_kg() const {
    return ball_mass_uncertainty_kg.value_or(kDefaultBallMassUncertaintyKg);
  }
  double ball_diameter_sigma_m() const {
    return ball_diameter_uncertainty_m.value_or(kDefaultBallDiameterUncertaintyM);
  }
  // Model parameters with the model's default drag coefficient (to be fitted).
  model::ParamsD params() const;
};

struct Camera {
  // Pivot pixel (x right, y down) shared by all runs; absent means find it.
  std::optional<std::array<double, 2>> pivot_px;
  // An OpenCV calibration file (calibration_file.h; windbob-calibrate writes
  // one): resolved path, empty when absent, and what it holds once read (absent
  // while the file is missing and files are not required: a stage that needs it
  // then says so).
  std::string calibration_file;
  std::optional<CameraCalibration> calibration;
  // Pinhole intrinsics typed in by hand (pixel centres at integers): focal
  // length in pixels (square pixels) and the principal point; absent principal
  // point = the image centre ((width − 1)/2, (height − 1)/2). With a focal
  // length, kinematics corrects perspective and measures φ (README,
  // "## Manifest"); principal_px without focal_px is an error. Beside a
  // calibration file they may repeat its values but not contradict them.
  std::optional<double> focal_px;
  std::optional<std::array<double, 2>> principal_px;
  // The lens's Brown–Conrady coefficients k1, k2, p1, p2, k3 (OpenCV's
  // convention; camera.distortion), only with focal_px: kinematics undistorts
  // the ball centres with them.
  std::optional<std::array<double, 5>> distortion;
  // Fractional uncertainty (1σ) of the container's frame rate against the
  // camera's real one. Webcam clocks and their frame timing are off by 1–2 %;
  // with σ = 1 % a 2 % error is a 2σ event (admitted), beyond 4 % implausible.
  std::optional<double> fps_uncertainty;
  static constexpr double kDefaultFpsUncertainty = 0.01;
  double fps_sigma() const { return fps_uncertainty.value_or(kDefaultFpsUncertainty); }
};

struct Tracking {
  // OpenCV HSV range of the ball (H 0..179, S and V 0..255); absent = automatic.
  std::optional<std::array<double, 3>> hsv_low, hsv_high;
};

struct Run {
  std::string id;
  RunKind kind = RunKind::kWind;
  std::optional<double> throttle_pct;    // blower throttle, 0..100
  std::string video;                     // resolved path
  std::string anemometer_log;            // resolved path; empty when absent
  std::optional<double> anemometer_m_s;  // single reading instead of a log
  // ISO-8601 local clock time of the video's first frame, e.g.
  // "2026-03-14T10:02:00"; lets a log with clock times be aligned to the video.
  std::string video_start_clock;
};

struct Manifest {
  std::string file;  // where it was read from (empty for one built in code)
  std::string campaign;
  Apparatus apparatus;
  Camera camera;
  Tracking tracking;
  std::vector<Run> runs;

  const Run* find_run(const std::string& id) const;  // nullptr when absent
};

struct ManifestReadOptions {
  bool require_files = true;  // videos, logs and calibration files must exist
};

// The manifest a path names: the path itself, or for a folder the manifest.json
// in it (what `windbob init FOLDER` writes).
std::string manifest_file(const std::string& path);

// Reads and validates `path` (a file, or a folder with manifest.json); throws
// windbob::InputError.
Manifest read_manifest(const std::string& path, const ManifestReadOptions& options = {});
// Validates an already parsed document; relative paths resolve against the folder
// of `file`.
Manifest manifest_from_json(const nlohmann::json& doc, const std::string& file,
                            const ManifestReadOptions& options = {});

// The "apparatus" and "camera" objects of a manifest's text, checked as
// read_manifest checks them (defaults for an absent object; files need not
// exist), for stages that keep only the manifest's text in the store.
struct ApparatusAndCamera {
  Apparatus apparatus;
  Camera camera;
};
ApparatusAndCamera apparatus_and_camera_from_text(const std::string& text, const std::string& file);

// The JSON form, with paths written relative to `base_dir`.
nlohmann::json manifest_to_json(const Manifest& manifest, const std::string& base_dir);
// Writes atomically (temporary file, then rename) with paths relative to the
// manifest's own folder.
void write_manifest(const Manifest& manifest, const std::string& path);

}  // namespace windbob::campaign
