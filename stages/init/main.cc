// windbob-init: writes a starting manifest from a folder of videos and
// anemometer logs (pipeline/init/init_campaign.h); a thin main.

#include <CLI/CLI.hpp>
#include <iostream>

#include "pipeline/init/init_campaign.h"
#include "stages/common/command_line.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Write FOLDER/manifest.json from the videos and anemometer logs in FOLDER: each video's\n"
      "size, frame rate, duration and first motion, a guess of the free swing, the logs\n"
      "matched to the runs by name, and a TODO (in \"_comment\") for what only you know:\n"
      "string length, ball mass and diameter, throttle per run. Refuses to overwrite an\n"
      "existing manifest unless --force.\n\n"
      "Example:\n"
      "  windbob init campaign/ && $EDITOR campaign/manifest.json && windbob run "
      "campaign/manifest.json",
      "windbob-init"};
  std::string folder;
  init::InitOptions options;
  bool verbose = false;
  app.add_option("folder", folder, "the folder of videos and logs")->required();
  app.add_option("--out", options.out, "the manifest to write (default FOLDER/manifest.json)");
  app.add_flag("--force", options.force, "overwrite an existing manifest");
  app.add_option("--scan-s", options.survey.scan_s, "seconds of each video scanned for motion")
      ->capture_default_str();
  stages::add_verbose_option(app, verbose);
  if (const auto status = stages::parse_command_line(app, argc, argv, verbose)) return *status;

  try {
    const init::InitResult r = init::init_campaign(folder, options);
    for (const auto& run : r.manifest["runs"])
      std::cerr << run["id"].get<std::string>() << " (" << run["kind"].get<std::string>()
                << "): " << run["_comment"][0].get<std::string>() << '\n';
    std::cerr << "wrote " << r.manifest_path << "; still to fill in:\n";
    for (const auto& t : r.todo) std::cerr << "  " << t << '\n';
    std::cout << r.manifest_path << '\n';
  } catch (const std::exception& e) {
    stages::report_error(app.get_name(), e.what());
    return stages::kExitFailed;
  }
  return stages::kExitOk;
}
