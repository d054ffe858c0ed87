// windbob-track: finds the ball in every frame of each decoded run and stores
// its centre and radius (or why there is none) per frame.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "pipeline/store/runs.h"
#include "pipeline/vision/track_stage.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{"Track the ball in every decoded run of the store (or one run): colour mask in\n"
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
    const store::Database db = store::Database::open_existing(store_path);
    std::vector<std::string> ids;
    if (!run_id.empty()) {
      ids.push_back(run_id);
    } else {
      for (const auto& r : store::list_runs(db)) ids.push_back(r.run_id);
    }
    if (ids.empty()) spdlog::warn("{}: no runs in the store", store_path);
    int failed = 0;
    for (const auto& id : ids) {
      try {
        const auto s = vision::run_track(db, id, opt);
        spdlog::info("track {}: {}", id, s.message);
      } catch (const std::exception& e) {
        ++failed;
        spdlog::error("track {}: {}", id, e.what());
      }
    }
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
