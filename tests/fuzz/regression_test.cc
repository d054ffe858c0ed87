// Every seed of tests/fuzz/corpus/<harness> must be accepted (they are valid
// inputs), and every input a fuzzer found a crash, leak or undefined behaviour
// with, kept in tests/fuzz/regressions/<harness>, must now be accepted or
// refused with an error naming its file — never crash or throw anything else.

#include <gtest/gtest.h>
#include <unistd.h>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {
namespace {

namespace fs = std::filesystem;

struct Harness {
  std::string name;
  std::function<FuzzOutcome(std::string_view)> entry;
  std::string file_named;  // what a refusal's message names
};

void PrintTo(const Harness& h, std::ostream* os) { *os << h.name; }

std::vector<Harness> harnesses() {
  return {{"manifest", fuzz_manifest, "manifest.json"},
          {"campaign_spec", fuzz_campaign_spec, "fuzz-spec.json"},
          {"anemometer_log", fuzz_anemometer_log, "fuzz-anemometer.csv"},
          {"image_sequence", fuzz_image_sequence, "fuzz"},
          {"video", fuzz_video, "windbob-fuzz-video-"}};
}

std::vector<fs::path> inputs(const std::string& folder) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(WINDBOB_FUZZ_DIR) / folder;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class FuzzInputs : public ::testing::TestWithParam<Harness> {};

// The video seeds are made at test time (no video is kept in the tree).
std::vector<fs::path> video_seeds() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("windbob-fuzz-video-seeds-" + std::to_string(::getpid()));
    const std::string cmd =
        "bash '" + std::string(WINDBOB_FUZZ_DIR) + "/make_video_seeds.sh' '" + d.string() + "'";
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "could not make the video seeds: " << cmd;
    return d;
  }();
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST_P(FuzzInputs, EverySeedIsAccepted) {
  const Harness& h = GetParam();
  const auto files = h.name == "video" ? video_seeds() : inputs("corpus/" + h.name);
  ASSERT_GE(files.size(), 2u) << "seed corpus of " << h.name << " missing";
  for (const fs::path& f : files) {
    const FuzzOutcome out = h.entry(read(f));
    EXPECT_TRUE(out.accepted) << f << ": " << out.error;
  }
}

TEST_P(FuzzInputs, EveryFoundInputFailsCleanly) {
  const Harness& h = GetParam();
  const auto files = inputs("regressions/" + h.name);
  if (files.empty()) GTEST_SKIP() << "no regression inputs for " << h.name;
  for (const fs::path& f : files) {
    FuzzOutcome out;
    EXPECT_NO_THROW(out = h.entry(read(f))) << f;
    if (!out.accepted)
      EXPECT_NE(out.error.find(h.file_named), std::string::npos) << f << ": " << out.error;
  }
}

INSTANTIATE_TEST_SUITE_P(Harnesses, FuzzInputs, ::testing::ValuesIn(harnesses()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace windbob::fuzz
