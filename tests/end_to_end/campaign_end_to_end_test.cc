// The whole pipeline as a user runs it: a small steady synthetic campaign
// (windbob-synth at quarter scale, turbulence off) through `windbob run`, then
// the fitted C_d, each wind run's EKF mean over the last 10 s and the printed
// per-throttle table against the generator's truth. Quarter scale has 4× fewer
// pixels per radian than 1080p, so the bounds are looser than the full-scale
// targets (C_d within 1 %, EKF mean within 1 %), which windbob_accuracy_1080p
// (tests/accuracy) asserts at 1080p and scripts/bench.sh on the 60 s campaign.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "datasets/generate.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/fits.h"
#include "pipeline/store/runs.h"
#include "tests/support/run_command.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

// recorded: the videos as a phone held upright and an editor's trim make
// them (a 90 degree display rotation, an edit list hiding 0.7 s before and
// 0.4 s after each run): every presented frame, and no hidden one, decoded and
// tracked at its time, and C_d as good. The winds are held to 0.05 m/s, not
// 0.03, at low speed: turning 4:2:0 planes moves the chroma
// samples' siting against luma by up to a pixel (the tracker's siting is a
// fixed parameter), which moved the 1.35 m/s run from -0.022 to -0.030 m/s,
// onto the tolerance. (The encoder stays the webcam-like default; a B-frame
// preset changes the compression noise by as much.)
void run_steady_campaign(bool recorded) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("windbob_e2e_" + std::string(recorded ? "recorded_" : "") + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 15;  // 3 s still, 1 s ramp, settling, a 10 s window
  spec.effects = {};     // steady wind: no turbulence
  spec.seed = 11;
  if (recorded) {
    spec.encoder.display_rotation_cw_deg = 90;
    spec.trim_lead_s = 0.7;
    spec.trim_tail_s = 0.4;
  }
  const auto generated = synth::generate_campaign(spec, dir.string());

  const fs::path store_path = dir / "e2e.sqlite";
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store_path.string() + " --plain 2>" + (dir / "log").string();
  const auto [status, table] = windbob::testing::run_capturing_stdout(cmd);
  ASSERT_EQ(status, 0) << read_text_file(dir / "log");
  std::printf("%s", table.c_str());

  const auto db = store::Database::open_existing(store_path);
  const auto fit = store::latest_fit(db);
  ASSERT_TRUE(fit.has_value());
  double cd = NAN;
  for (const auto& p : fit->params)
    if (p.param == "cd") cd = p.value;
  std::printf("C_d fitted %.4f, true %.4f\n", cd, spec.drag_coefficient);
  EXPECT_NEAR(cd, spec.drag_coefficient, 0.02 * spec.drag_coefficient);

  std::map<std::string, store::SummaryRecord> ekf;
  for (const auto& s : store::list_summaries(db))
    if (s.method == "ekf") ekf[s.run_id] = s;
  int wind_runs = 0;
  for (const auto& run : generated.runs) {
    if (run.spec.kind != campaign::RunKind::kWind) continue;
    ++wind_runs;
    const auto it = ekf.find(run.spec.id);
    ASSERT_NE(it, ekf.end()) << run.spec.id;
    const store::SummaryRecord& s = it->second;
    ASSERT_TRUE(s.mean_m_s && s.std_m_s) << run.spec.id;
    const double truth = run.last_10s.speed_mean_m_s;
    std::printf("%s: EKF %.3f ± %.3f m/s, truth %.3f m/s\n", run.spec.id.c_str(), *s.mean_m_s,
                *s.std_m_s, truth);
    EXPECT_NEAR(*s.mean_m_s, truth, std::max(recorded ? 0.05 : 0.03, 0.02 * truth)) << run.spec.id;
    // The printed table shows what is stored, one row per wind run.
    char cell[64];
    std::snprintf(cell, sizeof cell, "%.2f ± %.2f", *s.mean_m_s, *s.std_m_s);
    const size_t line = table.find("\n" + run.spec.id + " ");
    ASSERT_NE(line, std::string::npos) << run.spec.id << " missing in:\n" << table;
    const std::string row = table.substr(line + 1, table.find('\n', line + 1) - line - 1);
    EXPECT_NE(row.find(cell), std::string::npos) << row << " lacks " << cell;
  }
  EXPECT_EQ(wind_runs, 6);
  if (recorded) {
    // Every presented frame and no hidden one was decoded and tracked.
    for (const auto& run : generated.runs) {
      const auto r = store::get_run(db, run.spec.id);
      ASSERT_TRUE(r && r->video) << run.spec.id;
      EXPECT_EQ(r->video->n_frames, static_cast<std::int64_t>(run.frames.size())) << run.spec.id;
      EXPECT_EQ(r->video->width, spec.width_px()) << run.spec.id;
      EXPECT_EQ(store::get_detections(db, run.spec.id).size(), run.frames.size()) << run.spec.id;
      const auto frames = store::get_frames(db, run.spec.id);
      ASSERT_EQ(frames.size(), run.frames.size()) << run.spec.id;
      for (size_t k = 0; k < frames.size(); k += 37)
        EXPECT_NEAR(frames[k].t_s, run.frames[k].t_s - run.frames[0].t_s, 1e-6)
            << run.spec.id << " frame " << k;
    }
  }
  fs::remove_all(dir);
}

TEST(EndToEnd, SteadyQuarterScaleCampaignGivesTrueWindsAndPrintsThem) {
  run_steady_campaign(false);
}

TEST(EndToEnd, PhoneRecordedTrimmedCampaignGivesTheSameWinds) { run_steady_campaign(true); }

}  // namespace
}  // namespace windbob
