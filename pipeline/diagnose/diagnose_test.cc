// The discrepancy workflow on simulated angle histories with a known hidden
// effect (the model's Cartesian simulator with the effect switched on, seeded
// noise of 0.02°): the null campaign names nothing, distinct effects are named
// with their magnitude, look-alikes are reported ambiguous with an experiment.

#include "pipeline/diagnose/diagnose.h"

#include <gtest/gtest.h>

#include "pipeline/diagnose/simulated_campaign.h"

namespace windbob::diagnose {
namespace {

// Small enough for CI: a 20 s free swing and two 15 s wind runs.
testing::CampaignSpec small(const std::string& effect, double value) {
  testing::CampaignSpec s;
  s.effect = effect;
  s.value = value;
  s.free_duration_s = 20;
  s.wind_duration_s = 15;
  s.winds_m_s = {2.5, 5.5};
  return s;
}

Diagnosis run(const testing::CampaignSpec& s) {
  DiagnoseOptions o;
  const auto runs = testing::simulated_campaign(s, &o.manifest);
  return diagnose(runs, o);
}

const CandidateOutcome* row(const Diagnosis& d, int step, const std::string& effect) {
  for (const DiagnoseStep& st : d.steps)
    for (const CandidateOutcome& c : st.candidates)
      if (c.step == step && c.effect == effect) return &c;
  return nullptr;
}

TEST(Diagnose, NullCampaignNamesNothing) {
  const Diagnosis d = run(small("", 0));
  EXPECT_TRUE(d.named.empty()) << d.summary;
  ASSERT_EQ(d.steps.size(), 1u) << d.summary;
  const CandidateOutcome* none = row(d, 1, "none");
  ASSERT_NE(none, nullptr);
  EXPECT_EQ(none->verdict, "none");
  for (const CandidateOutcome& c : d.steps[0].candidates)
    if (c.effect != "none") {
      EXPECT_EQ(c.verdict, "rejected") << c.effect << ": " << c.message;
    }
  // Every candidate of the library was tried.
  EXPECT_EQ(d.steps[0].candidates.size(), candidate_library().size() + 1);
}

TEST(Diagnose, NamesLinearDampingWithItsMagnitude) {
  const Diagnosis d = run(small("linear_damping", 5e-5));
  ASSERT_FALSE(d.named.empty()) << d.summary;
  EXPECT_EQ(d.named.front(), "linear_damping") << d.summary;
  const CandidateOutcome* c = row(d, 1, "linear_damping");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->verdict, "added");
  EXPECT_NEAR(c->value, 5e-5, 0.25 * 5e-5);
  EXPECT_LT(c->rms_after_rad, 0.5 * c->rms_before_rad);
  EXPECT_EQ(d.named.size(), 1u) << d.summary;  // and then nothing else
  EXPECT_EQ(d.steps.back().candidates.back().verdict, "none");
}

TEST(Diagnose, NamesPivotStiffnessWithItsMagnitude) {
  const Diagnosis d = run(small("pivot_stiffness", 3e-4));
  ASSERT_EQ(d.named.size(), 1u) << d.summary;
  EXPECT_EQ(d.named.front(), "pivot_stiffness");
  const CandidateOutcome* c = row(d, 1, "pivot_stiffness");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->value, 3e-4, 0.25 * 3e-4);
  EXPECT_LT(c->rms_after_rad, 0.5 * c->rms_before_rad);
  // Its per-run gaps shrink where the effect shows: the free swing.
  ASSERT_FALSE(c->runs.empty());
  EXPECT_EQ(c->runs[0].run_id, "free");
  EXPECT_LT(c->runs[0].rms_after_rad, 0.5 * c->runs[0].rms_before_rad);
}

TEST(Diagnose, OutOfPlaneIsSeenInPhi) {
  const Diagnosis d = run(small("out_of_plane", 5.0));
  ASSERT_EQ(d.named.size(), 1u) << d.summary;
  EXPECT_EQ(d.named.front(), "out_of_plane");
  EXPECT_NEAR(row(d, 1, "out_of_plane")->value, 5.0, 0.25 * 5.0);
}

TEST(Disagreement, FrameRateErrorShowsAsAPeriodShift) {
  // The camera runs 1 % slow against its stated rate: stated periods are 1 %
  // shorter than the model's once the start-up transient is absorbed.
  DiagnoseOptions o;
  const auto runs = testing::simulated_campaign(small("frame_rate", -0.01), &o.manifest);
  std::vector<fit::RunSamples> samples;
  std::vector<std::vector<double>> phi;
  for (const auto& r : runs) samples.push_back(r.samples), phi.push_back(r.phi_rad);
  fit::FitOptions fo;
  fo.base = o.manifest;
  const fit::FitResult f = fit::fit_trajectories(samples, fo);
  const Disagreement dis = measure_disagreement(f, samples, phi);
  ASSERT_FALSE(dis.runs[0].wind_run);
  EXPECT_NEAR(dis.runs[0].period_shift[2], -0.01, 0.003) << dis.summary();
  EXPECT_GT(dis.rms_rad, 10 * dis.noise_rad);
  EXPECT_NEAR(dis.noise_rad, 0.02 * M_PI / 180, 0.1 * 0.02 * M_PI / 180);
}

}  // namespace
}  // namespace windbob::diagnose
