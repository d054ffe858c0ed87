// windbob-synth: makes a synthetic campaign (videos, anemometer logs, manifest and
// truth) with optional hidden effects. A thin main over generate_campaign().

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include <algorithm>
#include <filesystem>

#include "datasets/calibration_board.h"
#include "datasets/generate.h"
#include "datasets/profiles.h"
#include "stages/common/command_line.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Make a synthetic windbob campaign: one H.264 video per run, manifest.json (the\n"
      "pipeline's input), one anemometer log per wind run and truth.json. Without a\n"
      "SPEC.json it makes the default campaign (free swing from 84 deg, wind runs at\n"
      "throttle 20..70 %, 60 s each, 1920x1080 at 30 fps, 3 % turbulence).\n\n"
      "Examples:\n"
      "  windbob-synth --out campaign                     # the default campaign\n"
      "  windbob-synth --out small --scale 0.25 --duration-s 10\n"
      "  windbob-synth --out am --effect added_mass=0.5 --effect turbulence=0\n"
      "  windbob-synth --out phone --scale 0.25 --preset veryfast --rotate-cw-deg 90 --trim-lead-s "
      "0.7\n"
      "  windbob-synth --out lens --scale 0.3333 --distortion -0.3,0.1,0.001,0.001\n"
      "  windbob-synth --out lens --scale 0.3333 --distortion -0.3,0.1,0.001,0.001 "
      "--calibration-board\n",
      "windbob-synth"};
  bool verbose = false;
  stages::add_verbose_option(app, verbose);
  std::string spec_path, out_dir;
  double scale = 0, duration_s = 0;
  long long seed = -1;
  int jobs = 0;
  std::vector<std::string> effects;
  bool list_effects = false;
  std::string codec, container, preset, profile;
  int rotation_cw_deg = -1;
  double trim_lead_s = -1, trim_tail_s = -1;
  app.add_option("spec", spec_path, "campaign spec JSON (see README '## windbob-synth')")
      ->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder (created)");
  app.add_option("--scale", scale, "resolution scale: 1 = 1920x1080, 0.25 = 480x270");
  app.add_option("--duration-s", duration_s, "duration of every run in seconds");
  app.add_option("--seed", seed, "random seed (gusts, noise, clutter, meter)");
  app.add_option("--effect", effects,
                 "hidden effect ID=VALUE (or ID for its default magnitude); repeatable. "
                 "--list-effects shows ids, units and defaults");
  app.add_option("--jobs", jobs, "runs rendered in parallel (default: hardware threads)");
  app.add_option("--preset", preset,
                 "x264/x265 preset (default ultrafast, a webcam's; veryfast has B-frames)");
  app.add_option("--codec", codec, "encoder: libx264 (default), libx265, libvpx-vp9 or mjpeg");
  app.add_option("--container", container, "mp4 (default), mov, mkv, webm or avi");
  app.add_option("--rotate-cw-deg", rotation_cw_deg,
                 "display rotation a player applies (90: a phone filming upright); the frames are "
                 "stored turned back, the truth is for the shown picture");
  app.add_option(
      "--trim-lead-s", trim_lead_s,
      "record this much before each run and hide it with an MP4 edit list, as an editor's trim");
  app.add_option("--trim-tail-s", trim_tail_s, "the same after each run");
  app.add_option("--profile", profile,
                 "a named setup on top of the spec: long_pendulum (a 50 g, 65 mm bob on 1.7 m, "
                 "a +-10 deg free swing, the pivot above the frame)");
  app.add_flag("--list-effects", list_effects, "print the hidden effects and exit");
  // Recorded-style looks and starts.
  std::string ball_colour;
  bool two_tone_ball = false, plain_wall = false, no_still_start = false;
  app.add_option(
      "--ball-colour", ball_colour,
      "the ball's colour: pink (default), red, orange, yellow, green, blue, purple or R,G,B");
  app.add_flag("--two-tone-ball", two_tone_ball,
               "only the ball's half away from the pivot coloured, the other nearly white");
  app.add_flag("--plain-wall", plain_wall,
               "a bare wall behind the ball (no posters, shelf or desk)");
  app.add_flag(
      "--no-still-start", no_still_start,
      "every run in motion from its first frame: the free swing not held before its release, "
      "the blower starting with the video");
  std::vector<double> distortion;
  bool calibration_board = false;
  int board_views = 0;
  app.add_option("--distortion", distortion,
                 "the lens: K1,K2,P1,P2[,K3], Brown-Conrady in OpenCV's convention (default none)")
      ->delimiter(',')
      ->expected(4, 5);
  app.add_flag(
      "--calibration-board", calibration_board,
      "instead of the campaign, film a chessboard (9x6 inner corners, 30 mm squares) at many "
      "poses through the campaign's camera: OUT/board.mp4 and OUT/board_truth.json");
  app.add_option("--board-views", board_views, "poses of the calibration board (default 40)");
  int board_supersample = 0;
  app.add_option(
      "--board-supersample", board_supersample,
      "S: the board is rendered with SxS sub-pixels per pixel (default 4; 2 at 1080p keeps "
      "the ray table at 66 MB)");
  if (const auto status = stages::parse_command_line(app, argc, argv, verbose)) return *status;

  try {
    if (list_effects) {
      for (const auto& e : synth::effect_catalogue())
        std::cout << e.id << "  [" << e.unit << "]  default " << e.default_value << "  "
                  << e.meaning << '\n';
      return 0;
    }
    if (out_dir.empty()) {
      stages::report_error(app.get_name(), "--out DIR is required");
      std::cerr << app.help();
      return stages::kExitUsage;
    }
    synth::CampaignSpec spec;
    if (!spec_path.empty())
      spec = synth::spec_from_json(JsonReader(JsonReader::parse_file(spec_path), spec_path));
    if (!profile.empty()) synth::apply_profile(spec, profile);
    if (scale > 0) spec.scale = scale;
    if (duration_s > 0) {
      spec.duration_s = duration_s;
      for (auto& r : spec.runs) r.duration_s = 0;
    }
    if (seed >= 0) spec.seed = static_cast<uint64_t>(seed);
    if (!codec.empty()) spec.encoder.codec = codec;
    if (!preset.empty()) spec.encoder.preset = preset;
    if (!container.empty()) spec.container = container;
    if (rotation_cw_deg >= 0) spec.encoder.display_rotation_cw_deg = rotation_cw_deg;
    if (trim_lead_s >= 0) spec.trim_lead_s = trim_lead_s;
    if (trim_tail_s >= 0) spec.trim_tail_s = trim_tail_s;
    if (!ball_colour.empty()) spec.look.ball_colour = ball_colour;
    if (two_tone_ball) spec.look.two_tone_ball = true;
    if (plain_wall) spec.look.plain_wall = true;
    if (no_still_start) spec.release_s = spec.still_s = 0;
    if (!distortion.empty()) {
      auto& d = spec.lens_distortion;
      d.k1 = distortion[0];
      d.k2 = distortion[1];
      d.p1 = distortion[2];
      d.p2 = distortion[3];
      d.k3 = distortion.size() > 4 ? distortion[4] : 0;
    }
    for (const std::string& e : effects) {
      const auto eq = e.find('=');
      const std::string id = e.substr(0, eq);
      synth::require_known_effect(id);
      double value = synth::find_effect(id)->default_value;
      if (eq != std::string::npos) {
        try {
          size_t used = 0;
          value = std::stod(e.substr(eq + 1), &used);
          if (used != e.size() - eq - 1) throw std::invalid_argument("trailing characters");
        } catch (const std::exception&) {
          throw std::invalid_argument("--effect " + e + ": expected ID=NUMBER");
        }
      }
      spec.effects[id] = value;
    }
    synth::validate(spec);
    if (calibration_board) {
      synth::BoardSpec board;
      board.seed = spec.seed;
      if (board_views > 0) board.views = board_views;
      if (board_supersample > 0) board.supersample = board_supersample;
      // A calibration is filmed still and sharp: a higher quality than the runs'.
      synth::EncoderOptions encoder = spec.encoder;
      encoder.crf = std::min(encoder.crf, 15);
      std::filesystem::create_directories(out_dir);
      const auto video = (std::filesystem::path(out_dir) / "board.mp4").string();
      const auto truth =
          synth::render_board_video(synth::campaign_camera(spec), board, video, encoder);
      synth::write_board_truth(truth,
                               (std::filesystem::path(out_dir) / "board_truth.json").string());
      spdlog::info("calibration board: {} views at {}x{} into {}", truth.views.size(),
                   spec.width_px(), spec.height_px(), video);
      return 0;
    }
    spdlog::info("making {} runs at {}x{}, {} s each, seed {}, into {}", spec.runs.size(),
                 spec.width_px(), spec.height_px(), spec.duration_s, spec.seed, out_dir);
    for (const auto& [id, v] : spec.effects) spdlog::info("effect {} = {}", id, v);
    synth::GenerateOptions options;
    options.jobs = jobs;
    options.on_run_done = [](const synth::RunTruth& t, double secs) {
      spdlog::info("run {}: {} frames in {:.1f} s ({:.0f} fps){}", t.spec.id, t.frames.size(), secs,
                   t.frames.size() / secs,
                   t.slack.slack_steps > 0 ? " — warning: string went slack" : "");
    };
    const auto out = synth::generate_campaign(spec, out_dir, options);
    spdlog::info("done in {:.1f} s: {} and {}", out.seconds, out.manifest, out.truth);
  } catch (const std::exception& e) {
    stages::report_error(app.get_name(), e.what());
    return stages::kExitFailed;
  }
  return stages::kExitOk;
}
