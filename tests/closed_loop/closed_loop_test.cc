// The loop closed into the wind estimates, against the generator's truth.
//
// A campaign built like the paper's Fig. 14: the blower's jet is a Gaussian of
// half-width 0.15 m centred on the ball's rest height, the anemometer is held at
// the rest position, and the ball, deflected, leaves the core and feels less
// wind. With the base model the estimates read low at high throttle (the gap
// the paper could only discuss); `windbob run --diagnose` must name the jet,
// estimate every run again with it, and then
//   * the well-tracked runs' corrected estimates meet the true wind at the rest
//     position: none beyond 3 u, at least three in four within U = 2u;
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

#include "pipeline/summary/anemometer_gap.h"
#include "pipeline/store/database.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"

namespace {

namespace fs = std::filesystem;
using namespace windbob;

void run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + cmd);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const store::SummaryRecord* find(const std::vector<store::SummaryRecord>& v, const std::string& run,
                                 const std::string& method) {
  for (const auto& s : v)
    if (s.run_id == run && s.method == method) return &s;
  return nullptr;
}

TEST(ClosedLoop, JetCampaignMeetsTheTruthAndTheAnemometer) {
  const std::string bin = WINDBOB_BIN_DIR;
  const fs::path dir = fs::temp_directory_path() / ("windbob_closed_loop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const double half_width_m = 0.15;
  run(bin + "/windbob-synth --out " + dir.string() +
      " --scale 0.25 --duration-s 30 --seed 7 --effect turbulence=0 --effect jet_profile=0.15 > " +
      dir.string() + ".synth.log 2>&1");
  const std::string store_path = (dir / "campaign.sqlite").string();
  run(bin + "/windbob run " + (dir / "manifest.json").string() + " --store " + store_path +
      " --plain --diagnose > " + dir.string() + ".run.log 2>&1");

  const nlohmann::json truth = nlohmann::json::parse(slurp(dir / "truth.json"));
  const auto db = store::Database::open_existing(store_path);
  const auto diagnosis = store::get_diagnosis(db);
  ASSERT_TRUE(diagnosis.has_value());
  std::printf("%s", diagnosis->summary.c_str());

  // The jet is named first, with its half-width.
  const store::DiscrepancyRow* jet = nullptr;
  for (const auto& r : diagnosis->rows)
    if (r.step == 1 && r.effect == "jet_profile" && (r.verdict == "added" || r.verdict == "ambiguous"))
      jet = &r;
  ASSERT_NE(jet, nullptr) << diagnosis->summary;
  ASSERT_TRUE(jet->value.has_value());
  EXPECT_NEAR(*jet->value, half_width_m, 0.25 * half_width_m) << jet->message;

  const std::string model = diagnosis->final_model;
  ASSERT_NE(model, store::kBaseModel);
  EXPECT_EQ(store::estimate_models(db), (std::vector<std::string>{store::kBaseModel, model}));
  const auto runs = store::list_runs(db);
  const auto base = store::list_summaries(db);
  const auto diag = store::list_summaries(db, model);

  std::map<std::string, double> true_wind;
  for (const auto& r : truth.at("runs"))
    if (r.at("kind") == "wind")
      true_wind[r.at("id").get<std::string>()] = r.at("wind_speed_last10s_mean_m_s").get<double>();

  int checked = 0, within_2u = 0;
  for (const auto& [run_id, w_true] : true_wind) {
    // A run whose window the tracker mostly lost says nothing about the model:
    // the coverage is the equilibrium method's frames with an angle.
    const store::SummaryRecord* eq = find(diag, run_id, "equilibrium");
    const store::SummaryRecord* ekf = find(diag, run_id, "ekf");
    ASSERT_NE(ekf, nullptr) << run_id;
    const double coverage = eq ? double(eq->n) / double(ekf->n) : 0;
    if (coverage < 0.8) {
      std::printf("[ skipped  ] %s: angles on %.0f %% of the window\n", run_id.c_str(), 100 * coverage);
      continue;
    }
    for (const char* method : {"equilibrium", "ekf", "ekf_smoothed"}) {
      const store::SummaryRecord* d = find(diag, run_id, method);
      const store::SummaryRecord* b = find(base, run_id, method);
      ASSERT_TRUE(d && d->mean_m_s && d->u_m_s && b && b->mean_m_s) << run_id << " " << method;
      std::printf("[ wind     ] %s %-12s true %.3f  base %.3f  diagnosed %.3f ± %.3f (u: scatter %.3f, model %.3f)\n",
                  run_id.c_str(), method, w_true, *b->mean_m_s, *d->mean_m_s, *d->u_m_s,
                  d->u_scatter_m_s.value_or(NAN), d->u_model_m_s.value_or(NAN));
      const double z = std::abs(*d->mean_m_s - w_true) / *d->u_m_s;
      // No run far outside its uncertainty (the base model misses t70 by 30 u) …
      EXPECT_LE(z, 3.0) << run_id << " " << method << ": diagnosed " << *d->mean_m_s << " ± "
                        << *d->u_m_s << " against the true " << w_true;
      ++checked;
      within_2u += z <= estimate::kGapCoverageFactor;
    }
  }
  // … and most within the expanded uncertainty. Measured: t70 lies at 2.5 u, the
  // jet's fitted half-width being 3 % wide of the truth, more than its fit and
  // leave-one-run-out uncertainties say.
  EXPECT_GE(checked, 12);
  EXPECT_GE(within_2u, 0.75 * checked) << within_2u << " of " << checked;

  const estimate::GapComparison g = estimate::compare_anemometer_gap(runs, base, diag, model, "ekf");
  for (const estimate::GapRow& r : g.rows) {
    std::printf("[ gap      ] %s: base %+.3f (U %.3f)  diagnosed %+.3f (U %.3f)\n", r.run_id.c_str(),
                r.gap_base_m_s.value_or(NAN), 2 * r.gap_base_u_m_s.value_or(NAN),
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
  const std::string log = slurp(dir.string() + ".run.log");
  EXPECT_NE(log.find("with the base model -> with " + model), std::string::npos);
  EXPECT_NE(log.find("mean gap"), std::string::npos);
  fs::path report;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().ends_with("_report")) report = e.path();
  ASSERT_FALSE(report.empty());
  for (const char* f : {"fig14_estimates_vs_anemometer.png", "fig14_estimates_vs_anemometer_diagnosed.png",
                        "anemometer_gap.png"})
    EXPECT_TRUE(fs::exists(report / "figures" / f)) << f;
  EXPECT_NE(slurp(report / "index.html").find("EKF " + model), std::string::npos);

  if (const char* keep = std::getenv("WINDBOB_SLOW_KEEP"); !(keep && std::string(keep) == "1")) {
    fs::remove_all(dir);
    fs::remove(dir.string() + ".synth.log");
    fs::remove(dir.string() + ".run.log");
  }
}

}  // namespace
