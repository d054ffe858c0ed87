// The budget rows round-trip, keep the budget's order, and go with their summary.

#include "pipeline/store/summary_budget.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/store/runs.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

TEST(SummaryBudgetStore, RoundTripsAndGoesWithItsSummary) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  {
    const Database db = Database::open((dir / "b.sqlite").string());
    put_run(db, {"w30", "wind", 30.0, "/v/w30.mp4", {}, {}, {}, {}});
    SummaryRecord s{"w30", "ekf", 10, 5, 15, 2.5, 0.1, 301, {}, {}, 0, 0.03, 0.01, 0.02, 0.04};
    replace_summaries(db, {s}, {});
    replace_summary_budget(db, {{"w30", "ekf", "pivot", 1.0, "px", 0.002, 0.002},
                                {"w30", "ekf", "turbulence", 0.03, "m/s", 1.0, 0.03},
                                {"w30", "ekf", "fitted_other", {}, "", {}, 0.0}});
    const auto rows = list_summary_budget(db);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].source, "turbulence");
    EXPECT_EQ(rows[1].source, "pivot");
    EXPECT_DOUBLE_EQ(*rows[1].sensitivity, 0.002);
    EXPECT_EQ(rows[1].input_unit, "px");
    EXPECT_FALSE(rows[2].input_sigma);
    EXPECT_DOUBLE_EQ(*rows[2].u_m_s, 0.0);
    // An unknown source, or a row without its summary, is refused.
    EXPECT_ANY_THROW(replace_summary_budget(db, {{"w30", "ekf", "luck", 1.0, "1", 1.0, 1.0}}));
    EXPECT_ANY_THROW(
        replace_summary_budget(db, {{"w30", "dynamic", "pivot", 1.0, "px", 1.0, 1.0}}));
    // New summaries of the model remove the old budget with the old rows.
    replace_summary_budget(db, {{"w30", "ekf", "pivot", 1.0, "px", 0.002, 0.002}});
    replace_summaries(db, {s}, {});
    EXPECT_TRUE(list_summary_budget(db).empty());
  }
}

}  // namespace
}  // namespace windbob::store
