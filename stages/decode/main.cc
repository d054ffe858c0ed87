// windbob-decode: records each run's frame timeline (packet timestamps), size,
// frame count, codec and checksum in the store — a cheap pass, no pixels decoded.

#include <CLI/CLI.hpp>

#include "pipeline/video/decode_stage.h"
#include "stages/common/stage_main.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Read the frame timeline of every run's video (or of the runs given) into the store.\n"
      "Skips runs whose video, options and code are unchanged since the last success.",
      "windbob-decode"};
  stages::StageCli cli;
  video::DecodeOptions opt;
  return stages::per_run_stage_main(
      argc, argv, app, cli, "decode even when the stored timeline is fresh",
      [&] {
        app.add_option("--image-fps", opt.timeline.image_sequence_fps,
                       "frame rate of image-sequence runs (images carry no timestamps)")
            ->capture_default_str();
      },
      [&](const store::Database& db, const std::string& id) {
        opt.force = cli.force;
        return video::run_decode(db, id, opt).message;
      });
}
