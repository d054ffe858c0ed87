// The loop closed into the wind estimates, against the generator's truth.
//
// A campaign built like the paper's Fig. 14: the blower's jet is a Gaussian of
// half-width 0.15 m centred on the ball's rest height, the anemometer is held at
// the rest position, and the ball, deflected, leaves the core and feels less
// wind. With the base model the estimates read low at high throttle (the gap
// the paper could only discuss); `windbob run --diagnose` must name the jet,
// estimate every run again with it, and then
//   * the well-tracked runs' corrected estimates meet the true wind at the rest
//     position as their uncertainty says: none beyond 3u, at most one beyond 2u;
//   * at 60 % and 70 % throttle the base gap to the anemometer exceeds its
//     expanded uncertainty and the diagnosed gap lies within its own;
//   * the RMS gap over the runs shrinks;
//   * the table and the report show both models.
// WINDBOB_SLOW_KEEP=1 keeps the campaign folder.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"
#include "pipeline/summary/anemometer_gap.h"
#include "tests/support/wind_truth.h"

namespace {

namespace fs = std::filesystem;
using namespace windbob;

void run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + cmd);
}

TEST(ClosedLoop, JetCampaignMeetsTheTruthAndTheAnemometer) {
  const std::string bin = WINDBOB_BIN_DIR;
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_closed_loop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const double half_width_m = 0.15;
  run(bin + "/windbob-synth --out " + dir.string() +
      " --scale 0.5 --duration-s 30 --seed 7 --effect turbulence=0 --effect jet_profile=0.15 > " +
      dir.string() + ".synth.log 2>&1");
  const std::string store_path = (dir / "campaign.sqlite").string();
  run(bin + "/windbob run " + (dir / "manifest.json").string() + " --store " + store_path +
      " --plain --diagnose > " + dir.string() + ".run.log 2>&1");

  const nlohmann::json truth = nlohmann::json::parse(read_text_file(dir / "truth.json"));
  const auto db = store::Database::open_existing(store_path);
  const auto diagnosis = store::get_diagnosis(db);
  ASSERT_TRUE(diagnosis.has_value());
  std::printf("%s", diagnosis->summary.c_str());

  // The jet is named first, with its half-width.
  const store::DiscrepancyRow* jet = nullptr;
  for (const auto& r : diagnosis->rows)
    if (r.step == 1 && r.effect == "jet_profile" &&
        (r.verdict == "added" || r.verdict == "ambiguous"))
      jet = &r;
  ASSERT_NE(jet, nullptr) << diagnosis->summary;
  ASSERT_TRUE(jet->value.has_value());
  EXPECT_NEAR(*jet->value, half_width_m, 0.03 * half_width_m)
      << jet->message;  // measured 0.7 % wide

  const std::string model = diagnosis->final_model;
  ASSERT_NE(model, store::kBaseModel);
  EXPECT_EQ(store::estimate_models(db), (std::vector<std::string>{store::kBaseModel, model}));
  const auto runs = store::list_runs(db);
  const auto base = store::list_summaries(db);
  const auto diag = store::list_summaries(db, model);

  const auto j = windbob::testing::judge_winds(diag, windbob::testing::true_wind_last10s(truth),
                                               {"equilibrium", "ekf", "ekf_smoothed"});
  for (const auto& s : j.skipped) std::printf("[ skipped  ] %s\n", s.c_str());
  for (const auto& v : j.judged) {
    const store::SummaryRecord* d = windbob::testing::find_summary(diag, v.run_id, v.method);
    const store::SummaryRecord* b = windbob::testing::find_summary(base, v.run_id, v.method);
    ASSERT_TRUE(d && b && b->mean_m_s) << v.run_id << " " << v.method;
    std::printf(
        "[ wind     ] %s %-12s true %.3f  base %.3f  diagnosed %.3f ± %.3f (%.1f u; u: scatter "
        "%.3f, "
        "model %.3f, angle %.3f)\n",
        v.run_id.c_str(), v.method.c_str(), v.true_m_s, *b->mean_m_s, v.mean_m_s, v.u_m_s, v.z(),
        d->u_scatter_m_s.value_or(NAN), d->u_model_m_s.value_or(NAN), d->u_angle_m_s.value_or(NAN));
  }
  // The corrected estimates meet the truth as their u says (the base model
  // misses t70 by about 100 u): none beyond 3u, at most one run beyond 2u.
  const auto c = windbob::testing::coverage_of(j.judged);
  std::printf("[ coverage ] %d runs: %d within 1 u, %d within 2 u, %d beyond 3 u\n", c.runs,
              c.within_1u, c.within_2u, c.beyond_3u);
  EXPECT_TRUE(windbob::testing::honest_coverage(c))
      << c.runs - c.within_2u << " runs beyond 2u, " << c.beyond_3u << " beyond 3u";
  EXPECT_GE(c.runs, 5) << "fewer than five wind runs could be judged";

  const estimate::GapComparison g =
      estimate::compare_anemometer_gap(runs, base, diag, model, "ekf");
  for (const estimate::GapRow& r : g.rows) {
    std::printf("[ gap      ] %s: base %+.3f (U %.3f)  diagnosed %+.3f (U %.3f)\n",
                r.run_id.c_str(), r.gap_base_m_s.value_or(NAN), 2 * r.gap_base_u_m_s.value_or(NAN),
                r.gap_diagnosed_m_s.value_or(NAN), 2 * r.gap_diagnosed_u_m_s.value_or(NAN));
    if (!r.throttle_pct || *r.throttle_pct < 60) continue;
    ASSERT_TRUE(r.gap_base_m_s && r.gap_diagnosed_m_s);
    EXPECT_GT(std::abs(*r.gap_base_m_s), estimate::kGapCoverageFactor * *r.gap_base_u_m_s)
        << r.run_id << ": the base model should read visibly low here";
    EXPECT_LT(*r.gap_base_m_s, 0) << r.run_id;
    EXPECT_LE(std::abs(*r.gap_diagnosed_m_s), estimate::kGapCoverageFactor * *r.gap_diagnosed_u_m_s)
        << r.run_id << ": the diagnosed gap should lie within its uncertainty";
  }
  std::printf("[ gap      ] RMS %.3f -> %.3f m/s, mean %+.3f -> %+.3f m/s over %zu runs\n",
              g.base.rms_m_s, g.diagnosed.rms_m_s, g.base.mean_m_s, g.diagnosed.mean_m_s, g.base.n);
  EXPECT_LT(g.diagnosed.rms_m_s, 0.5 * g.base.rms_m_s);

  // What the user reads: the table at the end of windbob run, and the report.
  const std::string log = read_text_file(dir.string() + ".run.log");
  EXPECT_NE(log.find("with the base model -> with " + model), std::string::npos);
  EXPECT_NE(log.find("mean gap"), std::string::npos);
  fs::path report;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().ends_with("_report")) report = e.path();
  ASSERT_FALSE(report.empty());
  for (const char* f : {"fig14_estimates_vs_anemometer.png",
                        "fig14_estimates_vs_anemometer_diagnosed.png", "anemometer_gap.png"})
    EXPECT_TRUE(fs::exists(report / "figures" / f)) << f;
  EXPECT_NE(read_text_file(report / "index.html").find("EKF " + model), std::string::npos);

  if (const char* keep = std::getenv("WINDBOB_SLOW_KEEP"); !(keep && std::string(keep) == "1")) {
    fs::remove_all(dir);
    fs::remove(dir.string() + ".synth.log");
    fs::remove(dir.string() + ".run.log");
  }
}

}  // namespace
