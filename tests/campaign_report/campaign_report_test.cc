// The report at the end of the real pipeline: a small synthetic campaign
// (windbob-synth) through `windbob run` (decode, track, kinematics, fit,
// estimate, summarize, report), then the report checked against the store and
// the generator's truth.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pipeline/campaign/driver_stages.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/report_queries.h"
#include "reports/report.h"

namespace windbob::reports {
namespace {

namespace fs = std::filesystem;

TEST(CampaignReport, SyntheticCampaignThroughWindbobRunGetsEveryFigure) {
  // Without the tracking stage the pipeline cannot turn video into angles, and
  // this test would check nothing: that is a failure.
  bool has_track = false;
  for (const auto& s : campaign::driver_stages()) has_track = has_track || s.name == "track";
  ASSERT_TRUE(has_track) << "windbob run has no track stage";
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_campaign_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // 12 s runs: the still start, the blower's ramp and a 10 s summary window.
  const std::string synth = std::string(WINDBOB_SYNTH_BIN) + " --out '" + (dir / "c").string() +
                            "' --scale 0.25 --duration-s 12 --seed 3 > '" +
                            (dir / "synth.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(synth.c_str()), 0) << synth;
  const fs::path store_path = dir / "c.sqlite";
  const std::string run =
      std::string(WINDBOB_BIN) + " run '" + (dir / "c" / "manifest.json").string() + "' --store '" +
      store_path.string() + "' --jobs 2 --plain > '" + (dir / "run.log").string() + "' 2>&1";
  const int rc = std::system(run.c_str());
  std::ifstream log(dir / "run.log");
  std::stringstream log_text;
  log_text << log.rdbuf();
  ASSERT_EQ(rc, 0) << log_text.str();

  // windbob run ended with the report beside the store.
  const fs::path report_dir = dir / "c_report";
  ASSERT_TRUE(fs::exists(report_dir / "index.html")) << log_text.str();
  for (const char* stem :
       {"fig07_simulated_estimators", "fig09_free_swing_fit", "fig10_pixel_track", "fig11_angles",
        "fig12a_throttle_histories", "fig12b_equilibrium_angle", "fig13_run_estimators",
        "fig14_estimates_vs_anemometer", "anemometer_gap",
        // the manifest gives intrinsics: the 3-D estimates' top view
        "wind_direction"})
    for (const char* ext : {".png", ".svg", ".dat", ".gp"}) {
      const fs::path p = report_dir / "figures" / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 100u) << p;
    }

  // The numbers the figures show against the generator's truth: the summary
  // window starts after the wind settled, so it is held to the steady wind
  // (truth's own last 10 s of a 12 s run reach back into the still start and
  // the ramp); loose, at quarter scale and with 3 % gusts over 7 s.
  const nlohmann::json truth = [&] {
    std::ifstream f(dir / "c" / "truth.json");
    return nlohmann::json::parse(f);
  }();
  const store::Database db = store::Database::open_existing(store_path.string());
  const auto fit = store::latest_fit(db);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->find("cd")->value, truth["drag_coefficient"].get<double>(),
              0.05 * truth["drag_coefficient"].get<double>());
  int compared = 0;
  for (const auto& s : store::list_summaries(db)) {
    if (s.method != "ekf" || !s.mean_m_s) continue;
    for (const auto& run : truth["runs"])
      if (run["id"] == s.run_id) {
        EXPECT_NEAR(*s.mean_m_s, run["wind_speed_m_s"].get<double>(), 0.25) << s.run_id;
        ++compared;
      }
  }
  EXPECT_EQ(compared, 6);

  // Rebuilt from the store alone (the videos gone), it draws the same figures.
  fs::remove_all(dir / "c");
  ReportOptions options;
  options.out_dir = dir / "again";
  const ReportResult r = run_report(db, options);
  EXPECT_EQ(r.figures_drawn, 10);
  EXPECT_EQ(r.figures_failed, 0);
  for (const char* t :
       {"campaign", "run", "detection", "kinematics", "fit", "estimate", "summary", "stage_run"})
    EXPECT_TRUE(fs::exists(r.dir / "csv" / (std::string(t) + ".csv"))) << t;
  const std::string stage_csv = [&] {
    std::ifstream f(r.dir / "csv" / "stage_run.csv");
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }();
  for (const char* stage : {"decode", "track", "kinematics", "fit", "estimate", "summarize"})
    EXPECT_NE(stage_csv.find(std::string(",") + stage + ","), std::string::npos) << stage;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob::reports
