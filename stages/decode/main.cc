// windbob-decode: records each run's frame timeline (packet timestamps), size,
// frame count, codec and checksum in the store — a cheap pass, no pixels decoded.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "pipeline/video/decode_stage.h"
#include "stages/common/each_run.h"
#include "stages/common/store_lock.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Read the frame timeline of every run's video (or of one run) into the store.\n"
      "Skips runs whose video, options and code are unchanged since the last success."};
  std::string store_path, run_id;
  video::DecodeOptions opt;
  app.add_option("--store", store_path, "the campaign's SQLite store")->required();
  app.add_option("--run", run_id, "only this run (default: every run in the store)");
  app.add_flag("--force", opt.force, "decode even when the stored timeline is fresh");
  app.add_option("--image-fps", opt.timeline.image_sequence_fps,
                 "frame rate of image-sequence runs (images carry no timestamps)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const auto lock = stages::lock_store(store_path);  // one writer per store
    const store::Database db = store::Database::open_existing(store_path);
    return stages::for_each_run(db, run_id, "decode", [&](const std::string& id) {
      return video::run_decode(db, id, opt).message;
    });
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
