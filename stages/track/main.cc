// windbob-track: finds the ball in every frame of each decoded run and stores
// its centre and radius (or why there is none) per frame.

#include <CLI/CLI.hpp>

#include "pipeline/vision/track_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Track the ball in every decoded run of the store (or the runs given): colour mask in\n"
      "the chroma planes (range from the manifest's tracking.hsv_low/hsv_high, or\n"
      "calibrated from the still first frames), region of interest around the\n"
      "predicted position, subpixel centre. Skips runs that are fresh.",
      "windbob-track"};
  stages::StageCli cli;
  vision::TrackOptions opt;
  const auto add_threads = [&] {
    app.add_option("--decoder-threads", opt.source.decoder_threads,
                   "threads of the video decoder (0: automatic)")
        ->capture_default_str();
  };
  return stages::per_run_stage_main(argc, argv, app, cli,
                                    "track even when the stored detections are fresh", add_threads,
                                    [&](const store::Database& db, const std::string& id) {
                                      opt.force = cli.force;
                                      return vision::run_track(db, id, opt).message;
                                    });
}
