// windbob-simulate: runs a scenario (JSON file or named preset) of the pendulum
// model and writes the trajectory as CSV.

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "pipeline/model/scenario.h"
#include "stages/common/command_line.h"

int main(int argc, char** argv) {
  using namespace windbob;
  CLI::App app{
      "Simulate the ball-on-a-string pendulum in wind and write a CSV trajectory:\n"
      "  " +
          std::string(model::kSimulationCsvHeader),
      "windbob-simulate"};
  std::string spec_path, preset, out_path;
  bool list = false, verbose = false;
  app.add_option("spec", spec_path,
                 "scenario JSON (params, initial, wind, duration_s, sample_rate_hz)")
      ->check(CLI::ExistingFile);
  app.add_option("--preset", preset,
                 "named scenario: planar_wind, large_swing, conical_orbit, "
                 "out_of_plane_wind, fig7");
  app.add_option("--out", out_path, "CSV file to write (default: standard output)");
  app.add_flag("--list-presets", list, "print the preset names and exit");
  stages::add_verbose_option(app, verbose);
  if (const auto status = stages::parse_command_line(app, argc, argv, verbose)) return *status;

  try {
    if (list) {
      for (const auto& n : model::preset_names()) std::cout << n << '\n';
      return stages::kExitOk;
    }
    if (spec_path.empty() == preset.empty()) {
      stages::report_error(app.get_name(), "give exactly one of a scenario file or --preset NAME");
      std::cerr << app.help();
      return stages::kExitUsage;
    }
    const model::Scenario sc =
        preset.empty()
            ? model::scenario_from_json(JsonReader(JsonReader::parse_file(spec_path), spec_path))
            : model::preset_scenario(preset);

    model::SlackReport slack;
    const auto samples = model::simulate(sc.params, sc.wind(), sc.initial_state(), sc.duration_s,
                                         1.0 / sc.sample_rate_hz, sc.max_step_s, &slack);
    if (slack.slack_steps > 0) {
      spdlog::warn(
          "string went slack in {} integration steps (first at t = {:.3f} s, minimum "
          "tension {:.3g} N); the model keeps the string taut, so the trajectory "
          "after that is not physical",
          slack.slack_steps, slack.first_slack_t_s, slack.min_tension_n);
    }
    if (out_path.empty()) {
      model::write_simulation_csv(std::cout, samples);
    } else {
      // Write beside the target and rename, so a failure never leaves half a file.
      const std::string tmp = out_path + ".tmp";
      {
        std::ofstream f(tmp);
        if (!f) throw std::runtime_error(out_path + ": cannot open for writing");
        model::write_simulation_csv(f, samples);
        if (!f.flush()) throw std::runtime_error(out_path + ": write failed");
      }
      if (std::rename(tmp.c_str(), out_path.c_str()) != 0)
        throw std::runtime_error(out_path + ": cannot move the finished file into place");
      spdlog::info("wrote {} samples of scenario '{}' to {}", samples.size(), sc.name, out_path);
    }
  } catch (const std::exception& e) {
    stages::report_error(app.get_name(), e.what());
    return stages::kExitFailed;
  }
  return stages::kExitOk;
}
