#pragma once
// The fuzzed entry points as plain functions: the libFuzzer harnesses
// (tests/fuzz/harness, clang only) and the regression test of the normal build
// call the same code. Each feeds one input through a pipeline parser and
// returns whether it was accepted; a clean rejection is the InputError (or the
// spec's std::invalid_argument) the pipeline throws for bad input. Anything
// else escapes: an unexpected exception, or a broken invariant reported as
// std::logic_error, is a finding, as is a crash.

#include <string>
#include <string_view>

namespace windbob::fuzz {

struct FuzzOutcome {
  bool accepted = false;
  std::string error;  // the rejection's message; names the input's file
};

// A manifest's text, read as windbob run reads it (the files it names need not
// exist); an accepted manifest must read back the same after write-out.
FuzzOutcome fuzz_manifest(std::string_view text);
// A windbob-synth spec file's text, checked as windbob-synth checks it; an
// accepted spec must survive spec_to_json unchanged.
FuzzOutcome fuzz_campaign_spec(std::string_view text);
// An anemometer log; a first line "#start=CLOCK" (a comment to the parser)
// gives the run's video_start_clock.
FuzzOutcome fuzz_anemometer_log(std::string_view text);
// Image-sequence names: "dir\n" then one file name a line (made in a fresh
// folder, then listed), or "pattern\n" then a printf pattern resolved in a
// folder holding frame_00003.png to frame_00007.png.
FuzzOutcome fuzz_image_sequence(std::string_view input);
// Video bytes, written to a temporary file: its timeline (demux only) and its
// first frames through the libav frame source.
FuzzOutcome fuzz_video(std::string_view bytes);

}  // namespace windbob::fuzz
