#pragma once
// The exit statuses of every windbob executable (docs/architecture.md).

namespace windbob::stages {

inline constexpr int kExitOk = 0;             // done, or fresh and skipped
inline constexpr int kExitFailed = 1;         // a stage or run failed; the others' results stand
inline constexpr int kExitUsage = 2;          // nothing done: bad command line, or an input
                                              // (store, manifest, folder) that cannot be used
inline constexpr int kExitSuspect = 3;        // windbob run: done, but a number rests on bad data
inline constexpr int kExitNoStage = 127;      // windbob NAME: windbob-NAME cannot be run
inline constexpr int kExitInterrupted = 130;  // Ctrl-C; a rerun picks up where it stopped

// The same for --help.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 done (or fresh, skipped); 1 a stage or run failed, the others' results "
    "stand; 2 nothing done: a bad command line, or an input (store, manifest, file) that "
    "cannot be used; 3 (windbob run) done, but a number of the table rests on damaged video "
    "frames (with --strict: on anything it marks '!'); 127 (windbob NAME) windbob-NAME cannot "
    "be run; 130 interrupted, a rerun goes on from there.";

}  // namespace windbob::stages
