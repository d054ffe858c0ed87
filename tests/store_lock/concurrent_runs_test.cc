// Two `windbob run` on one store, the second started 0.5 s after the first
// (windbob-synth's quarter-scale campaign: a free swing and one 8 s wind run).
// The oracle is the store's own bookkeeping: every stage of every run has
// exactly one stage_run row, and it is 'ok' — the second driver did no work.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "datasets/generate.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/database.h"
#include "pipeline/store/stage_runs.h"

namespace windbob {
namespace {

namespace fs = std::filesystem;

TEST(ConcurrentRuns, TheSecondWaitsForTheFirstAndFindsEverythingFresh) {
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_concurrent_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  synth::CampaignSpec spec;
  spec.scale = 0.25;
  spec.duration_s = 8;
  spec.seed = 3;
  std::vector<synth::RunSpec> runs;
  for (const synth::RunSpec& r : spec.runs)
    if (r.kind != campaign::RunKind::kWind || r.throttle_pct == 50) runs.push_back(r);
  spec.runs = runs;
  const auto generated = synth::generate_campaign(spec, dir.string());
  const fs::path store = dir / "c.sqlite";
  const std::string run = std::string(WINDBOB_BIN) + " run " + generated.manifest + " --store " +
                          store.string() + " --jobs 2 --plain";
  const std::string d = dir.string();
  const std::string script = "(" + run + " >" + d + "/out1 2>" + d + "/log1; echo $? >" + d +
                             "/status1) & " + "sleep 0.5; " + run + " >" + d + "/out2 2>" + d +
                             "/log2; echo $? >" + d + "/status2; wait";
  ASSERT_EQ(std::system(script.c_str()), 0);
  const std::string log1 = read_text_file(dir / "log1"), log2 = read_text_file(dir / "log2");
  EXPECT_EQ(std::stoi(read_text_file(dir / "status1")), 0) << log1;
  EXPECT_EQ(std::stoi(read_text_file(dir / "status2")), 0) << log2;

  // The second named the first while it waited, then skipped every stage.
  EXPECT_NE(log2.find("in use by pid "), std::string::npos) << log2;
  EXPECT_NE(log2.find("windbob run"), std::string::npos) << log2;

  const auto db = store::Database::open_existing(store.string());
  std::map<std::string, int> rows;
  for (const store::StageRun& s : store::list_stage_runs(db)) {
    EXPECT_EQ(s.status, "ok") << s.stage << " " << s.run_id.value_or("(campaign)");
    ++rows[s.stage + " " + s.run_id.value_or("(campaign)")];
  }
  // decode, track, kinematics per run; estimate per wind run; fit, summarize once.
  EXPECT_EQ(rows.size(), 2u * 3 + 1 + 2);
  for (const auto& [what, n] : rows) EXPECT_EQ(n, 1) << what << " ran " << n << " times";
  // The second's tally: every one of them fresh (the report is rebuilt on every run, by design).
  EXPECT_NE(log2.find("1 done, " + std::to_string(rows.size()) + " fresh, 0 failed"),
            std::string::npos)
      << log2;
  // Both print the same table.
  EXPECT_FALSE(read_text_file(dir / "out1").empty());
  EXPECT_EQ(read_text_file(dir / "out1"), read_text_file(dir / "out2"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob
