// windbob-track: finds the ball in every frame of each decoded run and stores
// its centre and radius (or why there is none) per frame.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "pipeline/vision/track_stage.h"
#include "stages/common/each_run.h"
#include "stages/common/store_lock.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Track the ball in every decoded run of the store (or one run): colour mask in\n"
      "the chroma planes (range from the manifest's tracking.hsv_low/hsv_high, or\n"
      "calibrated from the still first frames), region of interest around the\n"
      "predicted position, subpixel centre. Skips runs that are fresh."};
  std::string store_path, run_id;
  vision::TrackOptions opt;
  app.add_option("--store", store_path, "the campaign's SQLite store")->required();
  app.add_option("--run", run_id, "only this run (default: every run in the store)");
  app.add_flag("--force", opt.force, "track even when the stored detections are fresh");
  app.add_option("--threads", opt.source.decoder_threads, "decoder threads (0: automatic)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const auto lock = stages::lock_store(store_path);  // one writer per store
    const store::Database db = store::Database::open_existing(store_path);
    return stages::for_each_run(db, run_id, "track", [&](const std::string& id) {
      return vision::run_track(db, id, opt).message;
    });
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
