// windbob-estimate and windbob-summarize over a store holding simulated
// kinematics (known wind) and anemometer logs (known speed, seeded noise).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "pipeline/core/error.h"
#include "pipeline/estimate/estimate_stage.h"
#include "pipeline/estimate/simulated_history.h"
#include "pipeline/model/params_json.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "pipeline/store/stage_runs.h"
#include "pipeline/store/summary_budget.h"
#include "pipeline/summary/reestimate_stage.h"
#include "pipeline/summary/summarize_stage.h"
#include "tests/support/scratch_dir.h"

namespace windbob::estimate {
namespace {

namespace fs = std::filesystem;
constexpr double kNoise = 0.02 * std::numbers::pi / 180;

// The synthetic campaign's blower: wind = 0.5 + 0.075 · throttle (m/s).
double wind_at(double throttle_pct) { return 0.5 + 0.075 * throttle_pct; }

class StagesTest : public test_support::ScratchDirTest {
 protected:
  std::string file(const std::string& name) const { return scratch_.file(name); }

  // A wind run with simulated kinematics and a km/h anemometer log.
  void add_wind_run(const store::Database& db, const std::string& id, double throttle,
                    double duration_s, bool with_log = true) {
    const double W = wind_at(throttle);
    store::RunRecord run{id, "wind", throttle, "/videos/" + id + ".mp4", {}, {}, {}, {}};
    if (with_log) {
      run.anemometer_log = file(id + ".csv");
      std::ofstream f(*run.anemometer_log);
      std::mt19937 rng(static_cast<unsigned>(throttle));
      std::normal_distribution<double> n(0, 0.02 * W);
      f << "time_s,speed_km_h\n";
      for (double t = 0; t <= duration_s; t += 1.0)
        f << t << ',' << 3.6 * (t < 2 ? 0.0 : W + n(rng)) << '\n';
    }
    store::put_run(db, run);
    SimulationSpec spec;
    spec.wind = reference::ramped_wind({W, 0}, 2.0, 1.0);
    spec.duration_s = duration_s;
    spec.theta_noise_rad = kNoise;
    spec.seed = static_cast<std::uint32_t>(throttle);
    const SimulatedRun sim = simulate_history(spec);
    std::vector<store::KinematicsRow> rows;
    for (std::size_t k = 0; k < sim.history.size(); ++k)
      rows.push_back({sim.history.frame[k], sim.history.t_s[k], sim.history.theta_rad[k],
                      sim.history.theta_dot_rad_s[k], sim.history.theta_ddot_rad_s2[k], 0.0});
    rows[100].theta_rad.reset();  // a frame without a ball
    store::replace_kinematics(db, id, rows);
  }

  // What windbob-fit leaves behind: the newest 'base' fit with the true model.
  static void add_fit(const store::Database& db) {
    store::FitRecord f;
    f.model = "base";
    f.params = {{"cd", 0.45, 0.001}};
    f.params_json = model::params_to_json(model::ParamsD{}).dump();
    f.solver_report = "test";
    f.converged = true;
    store::insert_fit(db, f);
  }
};

TEST_F(StagesTest, EstimateThenSummarizeAgreesWithTruthAndTheAnemometer) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  add_fit(db);
  for (double thr : {30.0, 50.0, 70.0}) add_wind_run(db, "w" + std::to_string(int(thr)), thr, 25);
  add_wind_run(db, "short", 40, 6);
  store::put_run(db, {"free", "free_swing", {}, "/videos/free.mp4", {}, {}, {}, {}});

  const auto outcomes = run_estimate_stage(db, {});
  ASSERT_EQ(outcomes.size(), 4u);  // wind runs only
  for (const RunOutcome& o : outcomes) EXPECT_EQ(o.status, RunOutcome::Status::kOk) << o.message;

  const auto ekf = store::get_estimates(db, "w50", "ekf");
  ASSERT_EQ(ekf.size(), 751u);                 // 25 s at 30 fps, every frame
  EXPECT_TRUE(ekf[100].wind_m_s.has_value());  // predicted through the lost frame
  EXPECT_FALSE(store::get_estimates(db, "w50", "equilibrium")[100].wind_m_s.has_value());
  EXPECT_EQ(store::estimate_methods(db, "w50"),
            (std::vector<std::string>{"equilibrium", "dynamic", "ekf", "ekf_smoothed"}));
  const auto info = store::get_estimate_info(db, "w50", "ekf");
  ASSERT_TRUE(info && info->fit_id);
  EXPECT_EQ(info->n_frames, 751);

  const SummarizeOutcome s = run_summarize_stage(db, {});
  EXPECT_FALSE(s.skipped);
  // 3 long runs and the short one × 4 methods: the short run (6 s, the ramp at
  // 2–3 s) is summarised over what follows its settling, marked and warned.
  ASSERT_EQ(s.summaries.size(), 16u);
  bool warned = false;
  for (const std::string& w : s.warnings)
    warned = warned || (w.find("'short'") != std::string::npos &&
                        w.find("shorter than the 10.00 s summary window") != std::string::npos);
  EXPECT_TRUE(warned);
  // Each mean's uncertainty is its stored budget in quadrature (seven sources;
  // no camera geometry in this store, so no pivot part).
  const auto budget = store::list_summary_budget(db);
  EXPECT_EQ(budget.size(), 7 * s.summaries.size());
  for (const store::SummaryRecord& r : s.summaries) {
    double u2 = 0;
    int lines = 0;
    for (const store::BudgetRow& b : budget)
      if (b.run_id == r.run_id && b.method == r.method) {
        ++lines;
        if (b.u_m_s) u2 += *b.u_m_s * *b.u_m_s;
        if (b.source == "pivot") {
          EXPECT_FALSE(b.u_m_s);
        }
        if (b.source == "turbulence") {
          EXPECT_EQ(b.u_m_s, r.u_scatter_m_s);
        }
        if (b.source == "tracking") {
          EXPECT_NEAR(*b.u_m_s, *r.u_angle_m_s, 1e-12);
        }
      }
    EXPECT_EQ(lines, 7) << r.run_id << " " << r.method;
    ASSERT_TRUE(r.u_m_s);
    EXPECT_NEAR(*r.u_m_s, std::sqrt(u2), 1e-12) << r.run_id << " " << r.method;
  }
  std::vector<store::SummaryRecord> long_runs;
  for (const store::SummaryRecord& r : s.summaries) {
    ASSERT_TRUE(r.settle_s && r.coverage) << r.run_id;
    EXPECT_GE(*r.settle_s, 3.0) << r.run_id;  // after the ramp
    if (r.run_id != "short") {
      EXPECT_FALSE(r.window_short) << r.run_id;
      // One frame without a ball in 0…25 s, outside the window: every frame covered.
      EXPECT_DOUBLE_EQ(*r.coverage, 1.0) << r.run_id;
      long_runs.push_back(r);
      continue;
    }
    EXPECT_TRUE(r.window_short);
    EXPECT_DOUBLE_EQ(r.t_begin_s, *r.settle_s);
    EXPECT_DOUBLE_EQ(r.t_end_s, 6.0);
    if (r.method == "ekf") {
      EXPECT_NEAR(*r.mean_m_s, wind_at(40), 0.02 * wind_at(40));
    }
  }
  for (const store::SummaryRecord& r : long_runs) {
    const double thr = r.run_id == "w30" ? 30 : r.run_id == "w50" ? 50 : 70;
    const double W = wind_at(thr);
    EXPECT_DOUBLE_EQ(r.t_end_s, 25.0);
    EXPECT_DOUBLE_EQ(r.t_begin_s, 15.0);
    if (r.method == "ekf" || r.method == "ekf_smoothed") {
      EXPECT_NEAR(*r.mean_m_s, W, 0.01 * W) << r.run_id << " " << r.method;
      EXPECT_LE(*r.std_m_s, 0.05) << r.run_id << " " << r.method;
    }
    ASSERT_TRUE(r.mean_m_s) << r.run_id << " " << r.method;
    if (r.method == "dynamic") {
      EXPECT_NEAR(*r.mean_m_s, W, 1e-3) << r.run_id;  // exact rates
      EXPECT_GT(r.n, 290);                            // hardly any frame flagged
    }
    // 11 readings at 2 % noise: the mean is within 3σ/√11 of the truth.
    EXPECT_EQ(r.anemometer_n, 11);
    EXPECT_NEAR(*r.anemometer_mean_m_s, W, 3 * 0.02 * W / std::sqrt(11.0)) << r.run_id;
    EXPECT_GT(*r.anemometer_std_m_s, 0.0);
  }
  EXPECT_EQ(store::get_anemometer(db, "w50").size(), 26u);

  // Calibration lines recover the blower's line (and the anemometer's).
  ASSERT_EQ(s.calibrations.size(), 5u);
  for (const store::CalibrationRecord& c : s.calibrations) {
    EXPECT_EQ(c.n_runs, 4);  // the short run too
    const double tol = c.method == "anemometer"    ? 0.004
                       : c.method == "equilibrium" ? 0.002
                                                   : 0.0005;
    EXPECT_NEAR(c.slope_m_s_per_pct, 0.075, tol) << c.method;
    EXPECT_TRUE(c.slope_sigma_m_s_per_pct.has_value());
  }
  const std::string table = format_summary_table(store::list_runs(db), s.summaries, s.calibrations);
  EXPECT_NE(table.find("w50"), std::string::npos);
  EXPECT_NE(table.find(" short"), std::string::npos);  // the short run, marked
  EXPECT_NE(table.find("100 %"), std::string::npos);   // coverage per row
  std::printf("%s", table.c_str());

  // Unchanged inputs: summarize skips (estimate is skipped only when its
  // kinematics are traceable to a stage run, checked below).
  EXPECT_TRUE(run_summarize_stage(db, {}).skipped);
  SummarizeOptions five;
  five.window_s = 5;
  EXPECT_EQ(run_summarize_stage(db, five).summaries.front().window_s, 5.0);
}

TEST_F(StagesTest, EstimateSkipsWhenKinematicsAndSettingsAreUnchanged) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  add_fit(db);
  add_wind_run(db, "w40", 40, 12, false);
  const std::int64_t k = store::begin_stage_run(db, "kinematics", std::string("w40"), "h", "v");
  store::finish_stage_run(db, k, "ok");
  EXPECT_EQ(run_estimate_stage(db, {}).front().status, RunOutcome::Status::kOk);
  EXPECT_EQ(run_estimate_stage(db, {}).front().status, RunOutcome::Status::kSkipped);
  EstimateStageOptions changed;
  changed.methods.ekf.wind_walk_m2_s3 = 0.02;
  EXPECT_EQ(run_estimate_stage(db, changed).front().status, RunOutcome::Status::kOk);
  // A newer kinematics run makes it stale again.
  const std::int64_t k2 = store::begin_stage_run(db, "kinematics", std::string("w40"), "h2", "v");
  store::finish_stage_run(db, k2, "ok");
  EXPECT_EQ(run_estimate_stage(db, changed).front().status, RunOutcome::Status::kOk);
}

TEST_F(StagesTest, MissingFitAndMissingAnglesAreClearErrors) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  store::put_run(db, {"w1", "wind", 30.0, "/v.mp4", {}, {}, {}, {}});
  try {
    run_estimate_stage(db, {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("run windbob-fit first"), std::string::npos);
  }
  add_fit(db);
  const auto out = run_estimate_stage(db, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, RunOutcome::Status::kFailed);
  EXPECT_NE(out[0].message.find("no kinematics rows"), std::string::npos);
  EXPECT_EQ(store::latest_ok_stage_run(db, "estimate", std::string("w1")), std::nullopt);
}

TEST_F(StagesTest, BadAnemometerLogFailsAndKeepsThePreviousSummaries) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  add_fit(db);
  add_wind_run(db, "w30", 30, 12);
  add_wind_run(db, "w60", 60, 12);
  run_estimate_stage(db, {});
  ASSERT_EQ(run_summarize_stage(db, {}).summaries.size(), 8u);
  {
    std::ofstream f(file("w60.csv"), std::ios::app);
    f << "13,fast\n";
  }
  try {
    run_summarize_stage(db, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file("w60.csv"));
    EXPECT_EQ(e.where(), "line 15");
  }
  EXPECT_EQ(store::list_summaries(db).size(), 8u);
}

TEST_F(StagesTest, SingleManifestReadingStandsForTheRun) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  add_fit(db);
  add_wind_run(db, "w50", 50, 12, false);
  store::RunRecord r = *store::get_run(db, "w50");
  r.anemometer_m_s = 4.3;
  store::put_run(db, r);
  run_estimate_stage(db, {});
  const SummarizeOutcome s = run_summarize_stage(db, {});
  ASSERT_FALSE(s.summaries.empty());
  EXPECT_DOUBLE_EQ(*s.summaries.front().anemometer_mean_m_s, 4.3);
  EXPECT_FALSE(s.summaries.front().anemometer_std_m_s.has_value());
  EXPECT_EQ(s.summaries.front().anemometer_n, 1);
}

// The reestimate stage uses the diagnosis's final fit: with C_d 10 % higher
// the equilibrium wind of the base model falls by exactly √1.1 (W ∝ C_d^-½),
// beside the untouched base rows; a diagnosis that added nothing removes them.
TEST_F(StagesTest, ReestimateUsesTheFinalFitBesideTheBaseRows) {
  const store::Database db = store::Database::open(file("s.sqlite"));
  add_fit(db);
  for (double thr : {30.0, 50.0, 70.0}) add_wind_run(db, "w" + std::to_string(int(thr)), thr, 25);
  run_estimate_stage(db, {});
  run_summarize_stage(db, {});
  EXPECT_THROW(run_reestimate_stage(db, {}), std::runtime_error);  // no diagnosis yet

  store::FitRecord final_fit;
  final_fit.model = "diagnose_final";
  model::ParamsD P;
  P.drag_coefficient = 0.45 * 1.1;
  final_fit.params = {{"cd", P.drag_coefficient, 0.001}};
  final_fit.params_json = model::params_to_json(P).dump();
  final_fit.covariance_params = {"cd"};
  final_fit.covariance = {{1e-6}};
  final_fit.solver_report = "test";
  final_fit.converged = true;
  store::DiagnosisRecord d;
  d.final_model = "base + test_effect";
  d.summary = "test";
  {
    store::Transaction tx(db);
    d.final_fit_id = store::insert_fit(db, final_fit);
    store::replace_diagnosis(db, d);
    tx.commit();
  }
  const ReestimateOutcome out = run_reestimate_stage(db, {});
  EXPECT_EQ(out.model, "base + test_effect");
  EXPECT_EQ(store::estimate_models(db), (std::vector<std::string>{"base", "base + test_effect"}));
  const auto base = store::list_summaries(db);
  const auto diag = store::list_summaries(db, out.model);
  ASSERT_EQ(diag.size(), base.size());
  int compared = 0;
  for (const auto& b : base)
    for (const auto& x : diag)
      if (x.run_id == b.run_id && x.method == b.method && b.method == "equilibrium") {
        EXPECT_NEAR(*x.mean_m_s, *b.mean_m_s / std::sqrt(1.1), 1e-6 * *b.mean_m_s) << b.run_id;
        ASSERT_TRUE(x.u_m_s && x.u_model_m_s);
        // σ_Cd 0.001 of 0.495: σ_W = W σ / (2 C_d), at least (the run's N_eff is unknown here).
        EXPECT_GE(*x.u_model_m_s, 0.999 * *x.mean_m_s * 0.001 / (2 * P.drag_coefficient));
        ++compared;
      }
  EXPECT_EQ(compared, 3);
  EXPECT_EQ(store::list_calibrations(db, out.model).size(),
            4u);  // the methods; the anemometer's is base's
  // Each diagnosed summary keeps its budget, and the budget is its u.
  const auto budget = store::list_summary_budget(db, out.model);
  ASSERT_FALSE(budget.empty());
  for (const auto& x : diag) {
    double u2 = 0;
    for (const auto& row : budget)
      if (row.run_id == x.run_id && row.method == x.method && row.u_m_s)
        u2 += *row.u_m_s * *row.u_m_s;
    if (x.u_m_s) {
      EXPECT_NEAR(std::sqrt(u2), *x.u_m_s, 1e-9 + 1e-6 * *x.u_m_s) << x.run_id << " " << x.method;
    }
  }

  d.final_model = "base";
  {
    store::Transaction tx(db);
    store::replace_diagnosis(db, d);
    tx.commit();
  }
  const ReestimateOutcome none = run_reestimate_stage(db, {});
  EXPECT_NE(none.message.find("added nothing"), std::string::npos);
  EXPECT_EQ(store::estimate_models(db), (std::vector<std::string>{"base"}));
  EXPECT_EQ(store::list_summaries(db).size(), base.size());
}

TEST(OnTrueClock, TimesAndRatesFollowTheTimeScale) {
  AngleHistory h;
  for (int k = 0; k < 5; ++k) {
    h.frame.push_back(k);
    h.t_s.push_back(k / 30.0);
    h.theta_rad.push_back(0.1 * k);
    h.theta_dot_rad_s.push_back(3.0);
    h.theta_ddot_rad_s2.push_back(2.0);
  }
  const AngleHistory t = on_true_clock(h, 1.01);
  EXPECT_DOUBLE_EQ(t.t_s[4], 1.01 * 4 / 30.0);
  EXPECT_DOUBLE_EQ(t.theta_rad[4], 0.4);
  EXPECT_DOUBLE_EQ(t.theta_dot_rad_s[2], 3.0 / 1.01);
  EXPECT_DOUBLE_EQ(t.theta_ddot_rad_s2[2], 2.0 / (1.01 * 1.01));
  EXPECT_THROW(on_true_clock(h, 0), std::invalid_argument);
}

// Three look-alikes the diagnosis could not tell apart at step 1; the final
// model kept the first. Winds 5.0 / 5.3 / 4.7 m/s on one run: the choice's u is
// √((0² + 0.3² + 0.3²) / 3). A second, unambiguous step adds nothing; a run the
// chosen effect has no wind for gets no part.
TEST(ModelChoice, IsTheRmsOfTheLookAlikesWindsAboutTheChosenOne) {
  store::DiagnosisRecord d;
  d.final_model = "base + added_mass + wind_shear";
  const std::string p = store::kLookAlikeWindMetric;
  d.metrics = {{1, "t30", p + "added_mass", 5.0}, {1, "t30", p + "length_offset", 5.3},
               {1, "t30", p + "frame_rate", 4.7}, {1, "t40", p + "length_offset", 6.0},
               {1, "", "rms_rad", 0.001},         {2, "t30", "wind_m_s", 5.0}};
  const auto u = model_choice_uncertainty(d);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_NEAR(u.at("t30"), std::sqrt((0.09 + 0.09) / 3), 1e-12);

  // A group none of whose members the final model kept says nothing about it.
  d.final_model = "base + wind_shear";
  EXPECT_TRUE(model_choice_uncertainty(d).empty());
}

}  // namespace
}  // namespace windbob::estimate
