// The separating-experiment table against the candidate library: a renamed or
// misspelt candidate would silently fall back to the generic advice.

#include <gtest/gtest.h>

#include <string>

#include "pipeline/diagnose/candidates.h"

namespace windbob::diagnose {
namespace {

TEST(SeparatingExperiments, NameOnlyCandidatesOfTheLibraryAndAnswerEitherOrder) {
  const std::string generic = separating_experiment("no_such_effect", "nor_this_one");
  int pairs = 0;
  for (const SeparatingExperiment& e : separating_experiments()) {
    for (std::string_view name : e.one)
      EXPECT_NE(find_candidate(std::string(name)), nullptr) << name;
    for (std::string_view name : e.other)
      EXPECT_NE(find_candidate(std::string(name)), nullptr) << name;
    for (std::string_view a : e.one)
      for (std::string_view b : e.other) {
        const std::string ab = separating_experiment(std::string(a), std::string(b));
        EXPECT_EQ(ab, separating_experiment(std::string(b), std::string(a))) << a << " / " << b;
        EXPECT_NE(ab, generic) << a << " / " << b;
        ++pairs;
      }
  }
  EXPECT_GT(pairs, 0);
}

TEST(SeparatingExperiments, TheFrameRateAdviceSeparatesItFromTheLengthLikeEffects) {
  const std::string advice = separating_experiment("frame_rate", "added_mass");
  EXPECT_NE(advice.find("frame rate"), std::string::npos) << advice;
  EXPECT_EQ(advice, separating_experiment("length_offset", "frame_rate"));
  EXPECT_NE(advice, separating_experiment("added_mass", "length_offset"));
}

}  // namespace
}  // namespace windbob::diagnose
