// Summary windows of a real pipeline run: windbob-synth's quarter-scale
// campaign with 8 s wind runs (3 s still, a 1 s ramp, 3 % turbulence) through
// `windbob run`. The generator knows when the wind reached its level; the
// summary must start after it, be marked short (8 s leave less than 10 s after
// settling), say so in the log and the table, and its coverage must be the
// share of the window's frames the tracker found the ball in.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/generate.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/detections.h"
#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "tests/support/run_command.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

TEST(SummaryWindow, ShortRunsAreSummarisedAfterTheRampMarkedAndCovered) {
  const fs::path dir = fs::temp_directory_path() / ("windbob_window_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 8;
  spec.seed = 21;
  std::vector<synth::RunSpec> runs;
  for (const synth::RunSpec& r : spec.runs)
    if (r.kind != campaign::RunKind::kWind || r.throttle_pct == 20 || r.throttle_pct == 50 ||
        r.throttle_pct == 70)
      runs.push_back(r);
  runs.front().duration_s = 12;  // the free swing, long enough for the fit
  spec.runs = runs;
  const auto generated = synth::generate_campaign(spec, dir.string());

  const fs::path store_path = dir / "w.sqlite";
  const std::string cmd = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store_path.string() + " --jobs 2 --plain 2>" + (dir / "log").string();
  const auto [status, table] = windbob::testing::run_capturing_stdout(cmd);
  const std::string log = read_text_file(dir / "log");
  ASSERT_EQ(status, 0) << log;
  std::printf("%s", table.c_str());

  const auto db = store::Database::open_existing(store_path);
  const auto summaries = store::list_summaries(db);
  int wind_runs = 0;
  for (const auto& run : generated.runs) {
    if (run.spec.kind != campaign::RunKind::kWind) continue;
    ++wind_runs;
    const double ramp_end_s = run.wind_start_s + run.wind_ramp_s;
    // Frames the tracker found the ball in, a second count beside the
    // kinematics' angles that coverage is computed from.
    const auto balls = store::tracked_balls(db, run.spec.id);
    int methods = 0;
    for (const auto& s : summaries) {
      if (s.run_id != run.spec.id) continue;
      ++methods;
      ASSERT_TRUE(s.settle_s && s.coverage) << s.run_id;
      EXPECT_GE(*s.settle_s, ramp_end_s) << s.run_id;
      EXPECT_GE(s.t_begin_s, ramp_end_s) << s.run_id;
      EXPECT_TRUE(s.window_short) << s.run_id;
      EXPECT_LT(s.t_end_s - s.t_begin_s, s.window_s) << s.run_id;
      int frames = 0, found = 0;
      for (const auto& b : balls)
        if (b.t_s >= s.t_begin_s && b.t_s <= s.t_end_s) {
          ++frames;
          found += b.cx_px.has_value() ? 1 : 0;
        }
      ASSERT_GT(frames, 0) << s.run_id;
      EXPECT_NEAR(*s.coverage, static_cast<double>(found) / frames, 0.02) << s.run_id;
      if (s.method == "ekf")
        std::printf(
            "%s: settled at %.2f s (ramp ends %.2f s), window %.2f–%.2f s, coverage "
            "%.0f %%, EKF %.3f m/s, true wind %.3f m/s\n",
            s.run_id.c_str(), *s.settle_s, ramp_end_s, s.t_begin_s, s.t_end_s, 100 * *s.coverage,
            s.mean_m_s.value_or(NAN), run.wind_m_s.norm());
    }
    // The four planar methods and the three 3-D ones (the manifest gives intrinsics).
    EXPECT_EQ(methods, 7) << run.spec.id;
    // The table's row shows the coverage and the mark; the log warns by name.
    const size_t line = table.find("\n" + run.spec.id + " ");
    ASSERT_NE(line, std::string::npos) << run.spec.id << " missing in:\n" << table;
    const std::string row = table.substr(line + 1, table.find('\n', line + 1) - line - 1);
    for (const auto& s : summaries)
      if (s.run_id == run.spec.id) {
        char cov[16];
        std::snprintf(cov, sizeof cov, "%.0f %%", 100 * *s.coverage);
        EXPECT_NE(row.find(cov), std::string::npos) << row << " lacks " << cov;
        break;
      }
    EXPECT_NE(row.find(" short"), std::string::npos) << row;
    EXPECT_NE(log.find("run '" + run.spec.id + "': only "), std::string::npos) << log;
  }
  EXPECT_EQ(wind_runs, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
