// windbob: the campaign driver. `windbob run MANIFEST` runs every stage over
// every run of a campaign into one SQLite store, in parallel, skipping what is
// fresh; Ctrl-C stops cleanly, and a rerun picks up where it stopped.
// `windbob STAGE ARGS...` runs the stage's own executable, windbob-STAGE, with
// ARGS (as `git` runs its commands), so one name on PATH reaches every stage.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string_view>
#include <thread>
#include <vector>

#include "pipeline/campaign/driver.h"
#include "pipeline/campaign/results_table.h"
#include "stages/common/exit_status.h"

namespace {

using windbob::stages::kExitFailed;
using windbob::stages::kExitInterrupted;
using windbob::stages::kExitNoStage;
using windbob::stages::kExitOk;
using windbob::stages::kExitSuspect;  // a number rests on damaged frames (--strict: any suspect)
using windbob::stages::kExitUsage;

// The commands that are executables of their own; `windbob --help` lists them.
struct StageCommand {
  const char* name;  // runs windbob-<name>
  const char* summary;
};
constexpr StageCommand kStageCommands[] = {
    {"init", "write a starting manifest from a folder of videos and anemometer logs"},
    {"calibrate",
     "the camera's focal length, principal point and lens distortion from a chessboard"},
    {"decode", "read each run's frame timeline from its video into the store"},
    {"track", "find the ball in every frame of each decoded run"},
    {"kinematics", "turn the ball centres into θ, θ̇, θ̈ (and φ) per frame"},
    {"fit", "fit the drag coefficient to the free swing"},
    {"estimate", "estimate the wind of every wind run, four ways"},
    {"summarize", "each wind run's last seconds beside the anemometer; the throttle line"},
    {"diagnose", "find which missing physical effect the data supports"},
    {"report", "draw a store's figures, CSV exports and index.html"},
    {"simulate", "simulate the pendulum in wind into a CSV trajectory (no store)"},
    {"synth", "make a synthetic campaign with known truth (videos, logs, manifest)"},
};

const StageCommand* find_stage_command(std::string_view name) {
  for (const auto& c : kStageCommands)
    if (name == c.name) return &c;
  return nullptr;
}

// Replaces this process with windbob-<name> ARGS, so its exit status, output and
// signals are the stage's own. Looks next to this executable first, so an
// installed or built windbob runs its own stages, not others found on PATH.
[[noreturn]] void exec_stage(const StageCommand& c, int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::string program = std::string("windbob-") + c.name;
  std::error_code ec;
  const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / program;
  const bool have_beside = !ec && ::access(beside.c_str(), X_OK) == 0;
  std::string argv0 = have_beside ? beside.string() : program;
  std::vector<char*> args{argv0.data()};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  if (have_beside) {
    ::execv(beside.c_str(), args.data());
    std::cerr << "windbob: cannot run " << beside.string() << ": " << std::strerror(errno) << '\n';
  } else {
    ::execvp(program.c_str(), args.data());
    std::cerr << "windbob: cannot run " << program << ": " << std::strerror(errno) << " (not in "
              << (ec ? std::string("this executable's folder") : beside.parent_path().string())
              << ", nor on PATH)\n";
  }
  std::exit(kExitNoStage);  // the shell's status for a command that cannot be found or run
}

}  // namespace

int main(int argc, char** argv) {
  using namespace windbob;
  // Before anything else: a stage command becomes that stage's process.
  if (argc > 1 && argv[1][0] != '-') {
    if (const StageCommand* c = find_stage_command(argv[1])) exec_stage(*c, argc, argv);
    if (std::string_view(argv[1]) != "run") {
      std::cerr << "windbob: '" << argv[1] << "' is not a windbob command; the commands are run";
      for (const auto& c : kStageCommands) std::cerr << ", " << c.name;
      std::cerr << " (windbob --help says what each does)\n";
      return kExitUsage;
    }
  }
  campaign::install_stop_signal_handlers();  // first: a Ctrl-C at any moment stops cleanly
  CLI::App app{"windbob: wind speed from videos of a ping-pong ball pendulum"};
  app.require_subcommand(1);
  app.footer(std::string("`windbob NAME --help` shows a stage's options; every stage on a store "
                         "takes --store, --run ID (repeatable), --force and -v. ") +
             windbob::stages::kExitStatusHelp +
             " A stage run as windbob NAME exits with its own.\n");
  CLI::App* run = app.add_subcommand(
      "run",
      "Run every stage over every run of a campaign manifest (decode, kinematics, fit, "
      "estimate, summarize, …) into its store. Fresh stages are skipped; exit status 0 only "
      "when every stage of every run succeeded.");
  // Listed for --help only: main() has handed these to windbob-NAME already.
  for (const auto& c : kStageCommands)
    app.add_subcommand(c.name, c.summary)
        ->group("Stages (windbob NAME ARGS runs windbob-NAME ARGS)");
  std::string manifest;
  campaign::DriverOptions o;
  o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> force;
  bool plain = false;
  run->add_option("MANIFEST", manifest, "the campaign's manifest.json, or the folder holding it")
      ->required();
  run->add_option("--store", o.store_path,
                  "the SQLite store (default: next to the manifest, named after the campaign)");
  run->add_option("--jobs,-j", o.jobs, "runs processed in parallel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::string names;
  for (const auto& s : campaign::driver_stages_with_diagnose()) names += " " + s.name;
  run->add_option("--force", force, "redo a stage even when fresh (repeatable): all," + names);
  run->add_option("--until", o.until, "stop after this stage (e.g. kinematics)");
  run->add_flag("--plain", plain, "plain log lines even on a terminal");
  bool verbose = false;
  run->add_flag("-v,--verbose", verbose, "debug messages in the log");
  bool strict = false;
  run->add_flag("--strict", strict,
                "exit 3 when any number of the table is marked suspect (by default only when one "
                "rests on damaged video frames; the others warn)");
  bool diagnose = false;
  run->add_flag("--diagnose", diagnose,
                "also run the discrepancy workflow (windbob-diagnose) and estimate every wind run "
                "again with the diagnosed model, before the report");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help, or the error with a hint
  }
  if (!run->parsed()) {  // a stage name after an option: stages take their options after it
    std::cerr << "windbob: give the command first, e.g. windbob decode --store S\n";
    return kExitUsage;
  }

  spdlog::set_default_logger(spdlog::stderr_color_mt("windbob"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  o.force.insert(force.begin(), force.end());
  if (plain) o.progress = campaign::ProgressStyle::kLog;
  try {
    for (const char* s : {"diagnose", "reestimate"})
      diagnose = diagnose || o.until == s || o.force.count(s);
    const campaign::DriverResult r =
        campaign::run_campaign(manifest, o,
                               diagnose ? campaign::driver_stages_with_diagnose()
                                        : campaign::driver_stages());
    int counts[4] = {0, 0, 0, 0};
    for (const auto& s : r.outcomes) ++counts[static_cast<int>(s.status)];
    spdlog::info("store {}: {} done, {} fresh, {} failed, {} not run{}", r.store_path, counts[0],
                 counts[1], counts[2], counts[3], r.interrupted ? " (interrupted)" : "");
    // The answer the user came for, on standard output (logs go to stderr), also
    // after a partial failure: the other runs' results stand.
    if (const std::string table = campaign::results_table(r.store_path); !table.empty())
      std::cout << '\n' << table << std::flush;
    if (!r.ok()) {
      std::cerr << "windbob run: " << (r.interrupted ? "interrupted; rerun to continue\n" : "")
                << (r.failed() ? "failed stages:\n" : "");
      for (const auto& s : r.outcomes)
        if (s.status == campaign::StageOutcome::Status::kFailed)
          std::cerr << "  " << s.stage << " " << (s.run_id.empty() ? "(campaign)" : s.run_id)
                    << ": " << s.message << '\n';
      return r.interrupted ? kExitInterrupted : kExitFailed;
    }
    // Every stage ran; now whether what they found can be trusted.
    if (const auto suspect = campaign::suspect_numbers(r.store_path); !suspect.empty()) {
      std::cerr << "windbob run: " << suspect.size()
                << " number(s) of the table rest on bad data (marked '!'; docs/quality.md):\n";
      bool damaged = false;
      for (const auto& s : suspect) {
        std::cerr << "  " << s.line << '\n';
        damaged = damaged || s.damaged_frames;
      }
      if (damaged || strict) return kExitSuspect;
    }
  } catch (const std::exception& e) {
    std::cerr << "windbob run: error: " << e.what() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}
