// How the discrepancy workflow decides, against known truth: impossible and
// implausible values are rejected, the loop goes on with the best admissible
// candidate, and a residual no candidate explains ends 'unexplained' (the null
// campaign's 'none' is Diagnose.NullCampaignNamesNothing). Each campaign costs
// 10–40 s.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "pipeline/diagnose/diagnose.h"
#include "pipeline/diagnose/simulated_campaign.h"

namespace windbob::diagnose {
namespace {

// The CI campaign shape: a 20 s free swing and two 15 s wind runs.
testing::CampaignSpec small(const std::string& effect, double value) {
  testing::CampaignSpec s;
  s.effect = effect;
  s.value = value;
  s.free_duration_s = 20;
  s.wind_duration_s = 15;
  s.winds_m_s = {2.5, 5.5};
  return s;
}

// Diagnoses and prints every row, so a failure shows the whole decision.
Diagnosis diagnosed(const std::string& name, const std::vector<DiagnoseRun>& runs,
                    const DiagnoseOptions& o) {
  Diagnosis d = diagnose(runs, o);
  std::printf("%s:\n%s", name.c_str(), d.summary.c_str());
  for (const DiagnoseStep& st : d.steps)
    for (const CandidateOutcome& c : st.candidates)
      std::printf("  step %d %-16s %-11s value %-10.4g score %-10.1f %.200s\n", c.step,
                  c.effect.c_str(), c.verdict.c_str(), c.value, c.score, c.message.c_str());
  return d;
}

Diagnosis campaign(const std::string& effect, double value) {
  DiagnoseOptions o;
  const auto runs = testing::simulated_campaign(small(effect, value), &o.manifest);
  return diagnosed(effect, runs, o);
}

const CandidateOutcome* row(const Diagnosis& d, int step, const std::string& effect) {
  for (const DiagnoseStep& st : d.steps)
    for (const CandidateOutcome& c : st.candidates)
      if (c.step == step && c.effect == effect) return &c;
  return nullptr;
}

bool named(const CandidateOutcome& c) { return c.verdict == "added" || c.verdict == "ambiguous"; }

// The default plausibility range of a length offset: 4σ of ±2 mm.
constexpr double kLengthLimitM = 4 * 0.002;

// Named rows never carry an impossible or implausible value.
void expect_admissible(const Diagnosis& d) {
  for (const DiagnoseStep& st : d.steps)
    for (const CandidateOutcome& c : st.candidates) {
      if (!named(c)) continue;
      if (c.effect == "added_mass" || c.effect == "linear_damping" ||
          c.effect == "coulomb_friction" || c.effect == "pivot_stiffness") {
        EXPECT_GE(c.value, 0) << "step " << c.step << " " << c.effect << ": " << c.message;
      }
      if (c.effect == "length_offset") {
        EXPECT_LE(std::abs(c.value), kLengthLimitM) << "step " << c.step << ": " << c.message;
      }
    }
}

// The effect the loop goes on with scores no worse than any candidate it
// called a look-alike (and every look-alike is within the stated margin).
void expect_continues_with_the_best(const Diagnosis& d) {
  for (const DiagnoseStep& st : d.steps) {
    if (st.added.empty()) continue;
    const CandidateOutcome* chosen = row(d, st.step, st.added.front());
    ASSERT_NE(chosen, nullptr);
    for (const CandidateOutcome& c : st.candidates) {
      if (!named(c) || &c == chosen) continue;
      EXPECT_LE(chosen->score, c.score) << "step " << st.step << ": went on with " << chosen->effect
                                        << " over " << c.effect << ": " << c.message;
      EXPECT_LE(c.score, chosen->score + 10)
          << "step " << st.step << ": " << c.effect << " is not a look-alike of " << chosen->effect;
    }
  }
}

TEST(Admissibility, DomainsPriorsAndBounds) {
  const MeasurementPriors p;  // the manifest's defaults
  EXPECT_NEAR(p.length_sigma_m, std::hypot(0.002, 0.00025), 1e-12);
  EXPECT_DOUBLE_EQ(p.fps_sigma, 0.01);
  // Outside the domain by many σ: not physical, and the message names the domain.
  const Admissibility k = judge(*find_candidate("pivot_stiffness"), -3.5e-4, 1e-6, p, 4);
  EXPECT_FALSE(k.physical);
  EXPECT_EQ(k.why.rfind("k_n_m_rad = -0.00035 < 0: not physical (", 0), 0u) << k.why;
  // The open interval of the wake asymmetry excludes its ends.
  EXPECT_FALSE(judge(*find_candidate("wake_asymmetry"), 1.0, 1e-3, p, 4).admissible());
  EXPECT_NE(judge(*find_candidate("wake_asymmetry"), -1.2, 1e-3, p, 4)
                .why.find("a = -1.2 <= -1: not physical"),
            std::string::npos);
  EXPECT_TRUE(judge(*find_candidate("wake_asymmetry"), 0.3, 1e-3, p, 4).admissible());
  // Just below zero within its own errors: at the bound, rejected, not "unphysical".
  const Admissibility b = judge(*find_candidate("linear_damping"), -6e-8, 1.6e-7, p, 4);
  EXPECT_TRUE(b.physical);
  EXPECT_TRUE(b.at_bound);
  EXPECT_FALSE(b.admissible());
  // Inside the prior the penalty is (value / σ)²; beyond 4σ it is implausible.
  const Admissibility f = judge(*find_candidate("frame_rate"), -0.02, 1e-5, p, 4);
  EXPECT_TRUE(f.admissible());
  EXPECT_NEAR(f.prior_penalty, 4.0, 1e-9);
  const Admissibility l = judge(*find_candidate("length_offset"), -0.0238, 1e-5, p, 4);
  EXPECT_FALSE(l.plausible);
  EXPECT_NE(l.why.find("-23.8 mm is 11.8σ of the ±2.0 mm"), std::string::npos) << l.why;
  // A user who knows the string only to ±1 cm admits the same offset.
  campaign::Apparatus loose;
  loose.string_length_uncertainty_m = 0.01;
  const Admissibility l2 =
      judge(*find_candidate("length_offset"), -0.0238, 1e-5, MeasurementPriors(loose, {}), 4);
  EXPECT_TRUE(l2.admissible());
  EXPECT_NEAR(l2.prior_penalty, std::pow(0.0238 / std::hypot(0.01, 0.00025), 2), 1e-9);
  // Bounds that hold an added term admissible in later refits.
  model::ParamsD m;
  const auto lb = fit_bounds(*find_candidate("length_offset"), m, p, 4);
  EXPECT_NEAR(lb.first, m.length_m - 4 * p.length_sigma_m, 1e-12);
  EXPECT_NEAR(lb.second, m.length_m + 4 * p.length_sigma_m, 1e-12);
  const auto tb = fit_bounds(*find_candidate("frame_rate"), m, p, 4);
  EXPECT_NEAR(tb.first, 1 / 1.04, 1e-12);
  EXPECT_NEAR(tb.second, 1 / 0.96, 1e-12);
  EXPECT_EQ(fit_bounds(*find_candidate("added_mass"), m, p, 4).first, 0.0);
}

TEST(DiagnoseDecision, FrameRateErrorIsNamedFrameRate) {
  const Diagnosis d = campaign("frame_rate", -0.02);
  ASSERT_FALSE(d.named.empty()) << d.summary;
  EXPECT_EQ(d.named.front(), "frame_rate") << d.summary;
  const CandidateOutcome* fr = row(d, 1, "frame_rate");
  ASSERT_NE(fr, nullptr);
  EXPECT_TRUE(named(*fr)) << fr->message;
  EXPECT_NEAR(fr->value, -0.02, 0.1 * 0.02) << fr->message;
  expect_admissible(d);
  expect_continues_with_the_best(d);

  // The same period shift pulls C_a below zero: rejected, naming the domain.
  const CandidateOutcome* am = row(d, 1, "added_mass");
  ASSERT_NE(am, nullptr);
  ASSERT_LT(am->value, 0) << am->message;
  EXPECT_EQ(am->verdict, "rejected");
  EXPECT_NE(am->message.find("C_a = -"), std::string::npos) << am->message;
  EXPECT_NE(am->message.find("< 0: not physical"), std::string::npos) << am->message;
  // The length offset the same shift asks for is far outside the ±2 mm the
  // user is assumed to know the string to.
  const CandidateOutcome* lo = row(d, 1, "length_offset");
  ASSERT_NE(lo, nullptr);
  ASSERT_GT(std::abs(lo->value), kLengthLimitM) << lo->message;
  EXPECT_EQ(lo->verdict, "rejected");
  EXPECT_NE(lo->message.find("implausible"), std::string::npos) << lo->message;
}

TEST(DiagnoseDecision, AddedMassIsNamedAddedMass) {
  const Diagnosis d = campaign("added_mass", 0.5);
  ASSERT_FALSE(d.named.empty()) << d.summary;
  EXPECT_EQ(d.named.front(), "added_mass") << d.summary;
  const CandidateOutcome* am = row(d, 1, "added_mass");
  ASSERT_NE(am, nullptr);
  EXPECT_TRUE(named(*am)) << am->message;
  EXPECT_NEAR(am->value, 0.5, 0.25 * 0.5) << am->message;
  if (am->verdict == "ambiguous") {
    EXPECT_NE(am->message.find("To separate"), std::string::npos);
  }
  EXPECT_EQ(row(d, 1, "linear_damping")->verdict, "rejected");
  expect_admissible(d);
  expect_continues_with_the_best(d);
  // The final model holds no unphysical pivot stiffness.
  for (const DiagnoseStep& st : d.steps)
    for (const std::string& e : st.added) {
      const CandidateOutcome* c = row(d, st.step, e);
      if (e == "pivot_stiffness") {
        EXPECT_GE(c->value, 0) << c->message;
      }
    }
}

TEST(DiagnoseDecision, AResidualNoCandidateHasEndsUnexplained) {
  // A stand that vibrates at 1.7 Hz during the free swing: 0.2° of a
  // deterministic sinusoid on θ that no physical candidate of the library makes.
  DiagnoseOptions o;
  auto runs = testing::simulated_campaign(small("", 0), &o.manifest);
  const double amplitude_rad = 0.2 * std::numbers::pi / 180, f_hz = 1.7;
  for (DiagnoseRun& r : runs)
    if (!r.samples.wind_run)
      for (size_t i = 0; i < r.samples.t_s.size(); ++i)
        r.samples.theta_rad[i] +=
            amplitude_rad * std::sin(2 * std::numbers::pi * f_hz * r.samples.t_s[i]);
  const Diagnosis d = diagnosed("vibration", runs, o);
  ASSERT_FALSE(d.steps.empty());
  const CandidateOutcome& last = d.steps.back().candidates.back();
  EXPECT_EQ(last.effect, "none");
  EXPECT_EQ(last.verdict, "unexplained") << d.summary;
  const double ratio = d.final_fit.residual_rms_rad / d.steps.back().before.noise_rad;
  EXPECT_GT(ratio, o.unexplained_ratio);
  char r[32];
  std::snprintf(r, sizeof r, "%.1f× the noise floor", ratio);
  EXPECT_NE(last.message.find(r), std::string::npos) << last.message;
  // Its signature: the run that carries it and the frequency of its line.
  EXPECT_NE(last.message.find("free"), std::string::npos) << last.message;
  EXPECT_NE(last.message.find("1.7 Hz"), std::string::npos) << last.message;
}

}  // namespace
}  // namespace windbob::diagnose
