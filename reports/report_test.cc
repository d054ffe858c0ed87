// The whole report from a synthetic store: every figure drawn and non-empty,
// values in the figures' data files against the model's closed forms, notes
// (not crashes) where data is missing, and the folder replaced in one step.

#include "reports/report.h"
#include "pipeline/core/text_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/model/derived.h"
#include "pipeline/store/discrepancy.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/report_queries.h"
#include "reports/csv_export.h"
#include "reports/test_store.h"
#include "tests/support/scratch_dir.h"

namespace windbob::reports {
namespace {

namespace fs = std::filesystem;

// Rows of block `index` of a figure data file (comment lines skipped).
std::vector<std::vector<double>> data_block(const fs::path& file, int index) {
  std::ifstream f(file);
  std::vector<std::vector<double>> rows;
  int block = 0, blank = 0;
  for (std::string line; std::getline(f, line);) {
    if (line.empty()) {
      if (++blank == 2) ++block;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || block != index) continue;
    std::istringstream in(line);
    std::vector<double> row;
    for (std::string v; in >> v;) row.push_back(std::strtod(v.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

class ReportTest : public test_support::ScratchDirTest {};

TEST_F(ReportTest, DrawsEveryFigureWithItsFilesFromASyntheticStore) {
  const std::string store_path = scratch_.file("c.sqlite");
  testing::build_test_store(store_path);
  const store::Database db = store::Database::open_existing(store_path);
  ReportOptions options;
  options.out_dir = scratch_.path() / "report";
  const ReportResult r = run_report(db, options);
  EXPECT_EQ(r.figures_failed, 0);
  EXPECT_EQ(r.figures_drawn, 9);
  EXPECT_EQ(r.figures_missing, 1);  // the discrepancy workflow has not run
  EXPECT_TRUE(fs::exists(r.index_html));
  const fs::path figs = r.dir / "figures";
  for (const char* stem :
       {"fig07_simulated_estimators", "fig09_free_swing_fit", "fig10_pixel_track", "fig11_angles",
        "fig12a_throttle_histories", "fig12b_equilibrium_angle", "fig13_run_estimators",
        "fig14_estimates_vs_anemometer", "anemometer_gap"}) {
    for (const char* ext : {".png", ".svg", ".dat", ".gp"}) {
      const fs::path p = figs / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 100u) << p;
    }
  }
  const std::string html = read_text_file(r.index_html);
  for (const char* id : {"fig07", "fig09", "fig10", "fig11", "fig12a", "fig12b", "fig13", "fig14",
                         "anemometer_gap", "discrepancy"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // Without a diagnosis there is no second Fig. 14.
  EXPECT_EQ(html.find("id=\"fig14_diagnosed\""), std::string::npos);
  // Stage totals: the test store ran decode, track and kinematics once per run.
  EXPECT_NE(html.find("<tr><td>track</td><td>4</td><td>4</td><td>0</td><td>0</td>"),
            std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos) << "the page must work offline";
  EXPECT_EQ(html.find("https://"), std::string::npos) << "the page must work offline";
}

// With a diagnosis in the store the before/after figure is drawn: one bar series
// for the base model and one per added effect, per run, in degrees, from the
// stored per-run residuals.
TEST_F(ReportTest, DiscrepancyFigureDrawsTheStoredGapPerRunBeforeAndAfter) {
  const std::string store_path = scratch_.file("c.sqlite");
  testing::build_test_store(store_path);
  const store::Database db = store::Database::open_existing(store_path);
  const auto runs = store::list_runs(db);
  ASSERT_GE(runs.size(), 2u);
  store::DiagnosisRecord d;
  d.final_model = "base + linear_damping";
  d.summary = "linear damping named.";
  auto row = [&](int step, const std::string& effect, const std::string& verdict, double before,
                 double after) {
    store::DiscrepancyRow r;
    r.step = step, r.effect = effect, r.verdict = verdict;
    r.rms_before_rad = before, r.rms_after_rad = after;
    r.message = "test";
    for (size_t i = 0; i < runs.size(); ++i)
      r.runs.push_back({runs[i].run_id, before * (1 + 0.1 * i), after * (1 + 0.2 * i)});
    return r;
  };
  d.rows = {row(1, "linear_damping", "added", 0.004, 0.001),
            row(1, "added_mass", "rejected", 0.004, 0.0035), row(2, "none", "none", 0.001, 0.001)};
  {
    store::Transaction tx(db);
    store::replace_diagnosis(db, d);
    tx.commit();
  }
  ReportOptions options;
  options.out_dir = scratch_.path() / "report";
  const ReportResult r = run_report(db, options);
  EXPECT_EQ(r.figures_failed, 0);
  EXPECT_EQ(r.figures_missing, 0);
  const fs::path dat = r.dir / "figures" / "discrepancy_before_after.dat";
  ASSERT_TRUE(fs::exists(dat));
  const auto base = data_block(dat, 0), after = data_block(dat, 1);
  ASSERT_EQ(base.size(), runs.size());
  ASSERT_EQ(after.size(), runs.size());
  EXPECT_TRUE(data_block(dat, 2).empty()) << "a rejected candidate is not a step of the model";
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NEAR(base[i][1], 0.004 * (1 + 0.1 * i) * 180 / M_PI, 1e-8);
    EXPECT_NEAR(after[i][1], 0.001 * (1 + 0.2 * i) * 180 / M_PI, 1e-8);
    EXPECT_LT(base[i][0], after[i][0]) << "bars side by side, base first";
  }
  const std::string html = read_text_file(r.index_html);
  EXPECT_NE(html.find("discrepancy_before_after.png"), std::string::npos);
  EXPECT_NE(html.find("base + linear_damping"), std::string::npos);
}

// A diagnosis that ends 'unexplained' is stored as such, and the figure draws
// the noise floor the final model stays above.
TEST_F(ReportTest, DiscrepancyFigureDrawsTheNoiseFloorOfAnUnexplainedEnding) {
  const std::string store_path = scratch_.file("c.sqlite");
  testing::build_test_store(store_path);
  const store::Database db = store::Database::open_existing(store_path);
  const auto runs = store::list_runs(db);
  store::DiagnosisRecord d;
  d.final_model = "base";
  d.summary = "nothing explains it.";
  store::DiscrepancyRow r;
  r.step = 1, r.effect = "none", r.verdict = "unexplained";
  r.rms_before_rad = r.rms_after_rad = 0.001;
  r.message = "unexplained: residual 0.0573° = 5.7× the noise floor 0.0100°";
  for (const auto& run : runs) r.runs.push_back({run.run_id, 0.001, 0.001});
  d.rows = {r};
  d.metrics = {{1, "", "noise_rad", 0.0100 * M_PI / 180}};
  {
    store::Transaction tx(db);
    store::replace_diagnosis(db, d);
    tx.commit();
  }
  const auto back = store::get_diagnosis(db);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->rows.back().verdict, "unexplained");
  ReportOptions options;
  options.out_dir = scratch_.path() / "report";
  const ReportResult rep = run_report(db, options);
  EXPECT_EQ(rep.figures_failed, 0);
  const std::string script = read_text_file(rep.dir / "figures" / "discrepancy_before_after.gp");
  EXPECT_NE(script.find("0.01 with lines"), std::string::npos) << script;
  EXPECT_NE(script.find("noise floor 0.0100°"), std::string::npos) << script;
  EXPECT_NE(read_text_file(rep.index_html).find("stays well above (unexplained)"),
            std::string::npos);
}

// Builds the default test store once per test and reports it into scratch_.path()/report.
class SyntheticReportTest : public ReportTest {
 protected:
  void SetUp() override {
    ReportTest::SetUp();
    store_path_ = scratch_.file("c.sqlite");
    testing::build_test_store(store_path_, spec_);
  }
  ReportResult report(ReportOptions options = {}) {
    const store::Database db = store::Database::open_existing(store_path_);
    if (options.out_dir.empty()) options.out_dir = scratch_.path() / "report";
    return run_report(db, options);
  }
  testing::TestCampaign spec_;
  std::string store_path_;
};

TEST_F(SyntheticReportTest, FigureDataAgreeWithTheModelsClosedForms) {
  const ReportResult r = report();
  const fs::path figs = r.dir / "figures";
  // The report simulates with the fitted C_d (the store's newest fit).
  model::ParamsD P = spec_.truth;
  {
    const store::Database db = store::Database::open_existing(store_path_);
    const auto fit = store::latest_fit(db);
    ASSERT_TRUE(fit);
    P.drag_coefficient = fit->find("cd")->value;
    EXPECT_NEAR(P.drag_coefficient, spec_.truth.drag_coefficient, 1e-3);
  }

  // Fig. 12b: the curve is tan θ_eq = c W² / (m g).
  const auto curve = data_block(figs / "fig12b_equilibrium_angle.dat", 0);
  ASSERT_GT(curve.size(), 100u);
  for (const auto& row : curve) {
    const double analytic =
        std::atan(P.drag_constant_kg_m() * row[0] * row[0] / (P.ball_mass_kg * P.gravity_m_s2));
    EXPECT_NEAR(row[1], analytic * 180 / M_PI, 1e-6) << "W = " << row[0];
  }
  // Its points: each run's last-10-s mean angle at the anemometer reading (the
  // test store's anemometer is the true wind), near the curve.
  const auto points = data_block(figs / "fig12b_equilibrium_angle.dat", 1);
  ASSERT_EQ(points.size(), spec_.throttles_pct.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(points[i][0], testing::true_wind_m_s(spec_.throttles_pct[i]), 1e-9);
    EXPECT_NEAR(points[i][1], model::equilibrium_theta_rad(P, points[i][0]) * 180 / M_PI,
                3 * points[i][2] + 0.05);
  }

  // Fig. 7: dynamic exact, EKF within 2 % of 4.35 m/s by the end, equilibrium
  // settled by 10 s (the decay rate σ = (c/2m) W (1 + cos² θ_eq) ≈ 0.5 /s).
  const auto f7 = data_block(figs / "fig07_simulated_estimators.dat", 0);
  ASSERT_GT(f7.size(), 250u);
  for (std::size_t k = 1; k < f7.size(); ++k) EXPECT_NEAR(f7[k][3], 4.35, 1e-5) << f7[k][0];
  EXPECT_NEAR(f7.back()[4], 4.35, 0.02 * 4.35);
  EXPECT_NEAR(f7.back()[2], 4.35, 0.05);
  EXPECT_NEAR(f7[0][4], 2.5, 0.5) << "the EKF starts low";

  // Fig. 11: the overlay, simulated from rest with the ramp placed by the
  // measured rise, reproduces the store's θ (which the same model made).
  const auto meas = data_block(figs / "fig11_angles.dat", 0);
  const auto sim = data_block(figs / "fig11_angles.dat", 1);
  ASSERT_EQ(meas.size(), sim.size());
  double sum2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < meas.size(); ++k) {
    if (std::isnan(meas[k][1])) continue;
    sum2 += (meas[k][1] - sim[k][1]) * (meas[k][1] - sim[k][1]);
    ++n;
  }
  EXPECT_LT(std::sqrt(sum2 / n), 0.15) << "RMS of measured − simulated θ, degrees";

  // Fig. 14: the EKF's means per throttle are the summary table's, and the
  // estimates agree with the (perfect) anemometer of the test store.
  {
    const store::Database db = store::Database::open_existing(store_path_);
    const auto ekf =
        data_block(figs / "fig14_estimates_vs_anemometer.dat", 2);  // equilibrium, dynamic, ekf
    std::vector<store::SummaryRecord> want;
    for (const auto& s : store::list_summaries(db))
      if (s.method == "ekf") want.push_back(s);
    ASSERT_EQ(ekf.size(), want.size());
    for (std::size_t i = 0; i < ekf.size(); ++i) {
      EXPECT_NEAR(ekf[i][1], *want[i].mean_m_s, 1e-8);
      EXPECT_NEAR(ekf[i][1], testing::true_wind_m_s(spec_.throttles_pct[i]), 0.02);
      EXPECT_NEAR(ekf[i][0], spec_.throttles_pct[i] + 0.4, 1e-9);  // side-by-side offset
    }
    // Fig. 13: the EKF series of the featured run (t40) as stored.
    const auto rows = store::get_estimates(db, "t40", "ekf");
    const auto f13 = data_block(figs / "fig13_run_estimators.dat", 2);
    ASSERT_EQ(f13.size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); k += 41)
      if (rows[k].wind_m_s && !rows[k].outlier) {
        EXPECT_NEAR(f13[k][1], *rows[k].wind_m_s, 1e-8);
      }
    // The page's summary table shows the same numbers.
    char cell[64];
    std::snprintf(cell, sizeof cell, "<td>%.3f ± %.3f</td>", *want[1].mean_m_s, *want[1].std_m_s);
    EXPECT_NE(read_text_file(r.index_html).find(cell), std::string::npos) << cell;
    // The stored summary window of the featured run is shaded on its θ(t)
    // and wind plots, and the page lists each row's window and coverage.
    const store::SummaryRecord* t40 = nullptr;
    for (const auto& s : want)
      if (s.run_id == "t40") t40 = &s;
    ASSERT_TRUE(t40 && t40->coverage && t40->settle_s);
    char rect[96];
    std::snprintf(rect, sizeof rect, "rect from %.6g, graph 0 to %.6g, graph 1", t40->t_begin_s,
                  t40->t_end_s);
    for (const char* gp : {"fig11_angles.gp", "fig13_run_estimators.gp"})
      EXPECT_NE(read_text_file(figs / gp).find(rect), std::string::npos) << gp << " lacks " << rect;
    std::snprintf(cell, sizeof cell, "<td>%.2f–%.2f</td><td>%.2f</td><td>%.0f</td>", t40->t_begin_s,
                  t40->t_end_s, *t40->settle_s, 100 * *t40->coverage);
    EXPECT_NE(read_text_file(r.index_html).find(cell), std::string::npos) << cell;
    // The budget table closes each run with the summary's combined uncertainty.
    ASSERT_TRUE(t40->u_m_s);
    std::snprintf(cell, sizeof cell,
                  "<td>t40</td><td>combined standard uncertainty u</td><td></td><td></td>"
                  "<td>%.4f</td>",
                  *t40->u_m_s);
    EXPECT_NE(read_text_file(r.index_html).find(cell), std::string::npos) << cell;
  }

  // Fig. 10: pixel centres as the store holds them.
  const auto px = data_block(figs / "fig10_pixel_track.dat", 0);
  const store::Database db = store::Database::open_existing(store_path_);
  const store::PixelTrack track = store::read_pixel_track(db, "t40");
  ASSERT_EQ(px.size(), track.size());
  for (std::size_t k = 0; k < px.size(); k += 37)
    if (std::isfinite(track.cx_px[k])) {
      EXPECT_NEAR(px[k][1], track.cx_px[k], 1e-6);
    }
}

TEST_F(SyntheticReportTest, CsvExportsRoundTripEveryTable) {
  const ReportResult r = report();
  const store::Database db = store::Database::open_existing(store_path_);
  const auto tables = store::list_tables(db);
  EXPECT_EQ(r.tables_exported, tables.size());
  for (const std::string& table : tables) {
    SCOPED_TRACE(table);
    const store::TableDump dump = store::dump_table(db, table);
    std::ifstream f(r.dir / "csv" / (table + ".csv"));
    ASSERT_TRUE(f) << table;
    const CsvDocument doc = parse_csv(f, table + ".csv");
    ASSERT_EQ(doc.header, dump.columns);
    ASSERT_EQ(doc.rows.size(), dump.rows.size());
    for (std::size_t i = 0; i < dump.rows.size(); ++i)
      for (std::size_t j = 0; j < dump.columns.size(); ++j) {
        const store::Cell& want = dump.rows[i][j];
        const CsvField& got = doc.rows[i][j];
        if (std::holds_alternative<std::monostate>(want))
          EXPECT_TRUE(got.is_null()) << dump.columns[j];
        else if (const auto* v = std::get_if<std::int64_t>(&want))
          EXPECT_EQ(std::stoll(got.text), *v) << dump.columns[j];
        else if (const auto* d = std::get_if<double>(&want))
          EXPECT_EQ(std::strtod(got.text.c_str(), nullptr), *d) << dump.columns[j];
        else
          EXPECT_EQ(got.text, std::get<std::string>(want)) << dump.columns[j];
      }
  }
  for (const char* t : {"campaign", "run", "detection", "kinematics", "stage_run"})
    EXPECT_TRUE(fs::exists(r.dir / "csv" / (std::string(t) + ".csv"))) << t;
}

TEST_F(ReportTest, MissingDataGivesNotesNotACrash) {
  const std::string store_path = scratch_.file("partial.sqlite");
  testing::TestCampaign spec;
  spec.free_swing = false;
  spec.kinematics = false;  // tracked, but no angles yet
  spec.throttles_pct = {30};
  testing::build_test_store(store_path, spec);
  const store::Database db = store::Database::open_existing(store_path);
  ReportOptions options;
  options.out_dir = scratch_.path() / "report";
  const ReportResult r = run_report(db, options);
  EXPECT_EQ(r.figures_failed, 0);
  const std::string html = read_text_file(r.index_html);
  EXPECT_NE(html.find("The campaign has no free-swing run"), std::string::npos);
  EXPECT_NE(html.find("has no angles yet"), std::string::npos);
  // Fig. 10 needs detections only, Fig. 7 and 12b the model only.
  EXPECT_TRUE(fs::exists(r.dir / "figures" / "fig10_pixel_track.png"));
  EXPECT_TRUE(fs::exists(r.dir / "figures" / "fig07_simulated_estimators.png"));
  EXPECT_TRUE(fs::exists(r.dir / "figures" / "fig12b_equilibrium_angle.png"));
  EXPECT_FALSE(fs::exists(r.dir / "figures" / "fig11_angles.png"));

  // A store with nothing but its schema.
  const store::Database empty = store::Database::open(scratch_.file("empty.sqlite"));
  options.out_dir = scratch_.path() / "empty_report";
  const ReportResult e = run_report(empty, options);
  EXPECT_EQ(e.figures_failed, 0);
  EXPECT_EQ(e.figures_drawn, 2);  // Figs. 7 and 12b, from the model
  EXPECT_EQ(e.figures_missing, 8);
  EXPECT_NE(read_text_file(e.index_html).find("No run with tracked frames"), std::string::npos);
}

TEST_F(SyntheticReportTest, ReplacesAnOldReportWholeAndLeavesNoTemporaryFolder) {
  const fs::path out = scratch_.path() / "report";
  fs::create_directories(out);
  std::ofstream(out / "stale.txt") << "from an older report";
  const ReportResult r = report();
  EXPECT_EQ(r.dir, out);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_TRUE(fs::exists(out / "index.html"));
  for (const auto& e : fs::directory_iterator(scratch_.path()))
    EXPECT_EQ(e.path().filename().string().find(".report.tmp"), std::string::npos) << e.path();
}

TEST_F(SyntheticReportTest, AFailedReportLeavesWhatWasThere) {
  // The target is a file: nothing may be replaced, and no temporary folder left.
  const fs::path out = scratch_.path() / "taken";
  std::ofstream(out) << "not a folder";
  ReportOptions options;
  options.out_dir = out;
  EXPECT_THROW(report(options), std::exception);
  EXPECT_EQ(read_text_file(out), "not a folder");
  for (const auto& e : fs::directory_iterator(scratch_.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(SyntheticReportTest, AnUnknownFeaturedRunIsAnErrorNamingTheRuns) {
  ReportOptions options;
  options.featured_run_id = "t99";
  try {
    report(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no run 't99' in this store (runs: free, t20, t40, t60)"),
              std::string::npos)
        << e.what();
  }
  options.featured_run_id = "t60";
  const ReportResult r = report(options);
  EXPECT_NE(read_text_file(r.dir / "figures" / "fig11_angles.gp").find("run t60"),
            std::string::npos);
}

TEST_F(SyntheticReportTest, BrokenGnuplotBecomesFailedNotesOnACompletePage) {
  ReportOptions options;
  options.gnuplot.executable = "/nonexistent/gnuplot";
  const ReportResult r = report(options);
  EXPECT_EQ(r.figures_drawn, 0);
  EXPECT_GE(r.figures_failed, 5);
  EXPECT_NE(read_text_file(r.index_html).find("cannot run"), std::string::npos);
}

}  // namespace
}  // namespace windbob::reports

namespace windbob::reports {
namespace {

std::string run_command(const std::string& command, int* status) {
  std::string out;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  for (size_t n; p && (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int rc = p ? ::pclose(p) : -1;
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

TEST_F(ReportTest, CommandLinePrintsTheIndexPathAndNamesAMissingStore) {
  int status = 0;
  const std::string help = run_command(std::string(WINDBOB_REPORT_BIN) + " --help", &status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(help.find("--store"), std::string::npos);
  EXPECT_NE(help.find("--out"), std::string::npos);

  const std::string missing = scratch_.file("nope.sqlite");
  const std::string err =
      run_command(std::string(WINDBOB_REPORT_BIN) + " --store '" + missing + "'", &status);
  EXPECT_EQ(status, 2);  // nothing done: the input cannot be used
  EXPECT_NE(err.find(missing), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(missing)) << "a missing store is not created";

  const std::string store_path = scratch_.file("c.sqlite");
  testing::TestCampaign spec;
  spec.throttles_pct = {40};
  testing::build_test_store(store_path, spec);
  const std::string out = run_command(std::string(WINDBOB_REPORT_BIN) + " --store '" + store_path +
                                          "' --out '" + scratch_.file("r") + "'",
                                      &status);
  EXPECT_EQ(status, 0) << out;
  const std::string index = (scratch_.path() / "r" / "index.html").string();
  EXPECT_NE(out.find(index + "\n"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(index));
}

}  // namespace
}  // namespace windbob::reports
