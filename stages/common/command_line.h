#pragma once
// What the main of every windbob executable does the same way: -v, the log on
// standard error, a bad command line's exit status, and the form of an error.

#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "stages/common/exit_status.h"

namespace windbob::stages {

// -v/--verbose, for the executables that take no store.
inline void add_verbose_option(CLI::App& app, bool& verbose) {
  app.add_flag("-v,--verbose", verbose, "debug messages in the log");
}

// The one form of an error: "PROGRAM: error: WHAT" on standard error.
inline void report_error(std::string_view program, std::string_view what) {
  std::cerr << program << ": error: " << what << '\n';
}

// Parses the command line and sets up the log (on standard error; debug with
// -v). nullopt: go on; else the status to exit with at once (0 after --help,
// kExitUsage for a bad command line, CLI11's message printed).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             const bool& verbose) {
  if (app.get_footer().empty()) app.footer(std::string(kExitStatusHelp) + "\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int printed = app.exit(e);  // prints help, or the error with a hint
    return printed == 0 ? kExitOk : kExitUsage;
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt(app.get_name()));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  return std::nullopt;
}

}  // namespace windbob::stages
