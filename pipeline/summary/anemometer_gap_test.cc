// The gap to the anemometer against hand-computed values: gap = estimate −
// anemometer, u = √(u_est² + (std_anem / √n)²), left over beyond 2u, mean and
// RMS over the runs that have both models.

#include "pipeline/summary/anemometer_gap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace windbob::estimate {
namespace {

store::SummaryRecord summary(const std::string& run, double mean, double u, double anem,
                             double anem_std, int anem_n) {
  store::SummaryRecord s;
  s.run_id = run;
  s.method = "ekf";
  s.window_s = 10;
  s.mean_m_s = mean;
  s.u_m_s = u;
  s.anemometer_mean_m_s = anem;
  s.anemometer_std_m_s = anem_std;
  s.anemometer_n = anem_n;
  return s;
}

TEST(AnemometerGap, GapsTheirUncertaintyAndWhatIsLeftOver) {
  const std::vector<store::RunRecord> runs = {
      {"t60", "wind", 60.0, "/v/t60.mp4", {}, {}, {}, {}},
      {"t70", "wind", 70.0, "/v/t70.mp4", {}, {}, {}, {}},
      {"free", "free_swing", {}, "/v/free.mp4", {}, {}, {}, {}}};
  // Anemometer std 0.16 over 16 readings: u 0.04.
  const std::vector<store::SummaryRecord> base = {summary("t60", 5.27, 0.03, 5.50, 0.16, 16),
                                                  summary("t70", 6.02, 0.03, 6.70, 0.16, 16)};
  const std::vector<store::SummaryRecord> diag = {summary("t60", 5.48, 0.03, 5.50, 0.16, 16),
                                                  summary("t70", 6.58, 0.03, 6.70, 0.16, 16)};
  const GapComparison g = compare_anemometer_gap(runs, base, diag, "base + jet_profile", "ekf");
  ASSERT_EQ(g.rows.size(), 2u);  // the free swing has no gap
  const GapRow& a = g.rows[0];
  EXPECT_NEAR(a.anemometer_u_m_s, 0.04, 1e-12);
  EXPECT_NEAR(*a.gap_base_m_s, -0.23, 1e-12);
  EXPECT_NEAR(*a.gap_diagnosed_m_s, -0.02, 1e-12);
  EXPECT_NEAR(*a.gap_diagnosed_u_m_s, 0.05, 1e-12);  // √(0.03² + 0.04²)
  EXPECT_FALSE(a.left_over);                         // 0.02 < 2 · 0.05
  EXPECT_TRUE(g.rows[1].left_over);                  // 0.12 > 0.10
  EXPECT_NEAR(g.base.mean_m_s, -(0.23 + 0.68) / 2, 1e-12);
  EXPECT_NEAR(g.base.rms_m_s, std::sqrt((0.23 * 0.23 + 0.68 * 0.68) / 2), 1e-12);
  EXPECT_NEAR(g.diagnosed.mean_m_s, -(0.02 + 0.12) / 2, 1e-12);
  EXPECT_EQ(g.diagnosed.n, 2u);

  // Without a diagnosis the base gap decides what is left over.
  const GapComparison only = compare_anemometer_gap(runs, base, {}, "", "ekf");
  EXPECT_TRUE(only.diagnosed_model.empty());
  EXPECT_TRUE(only.rows[0].left_over && only.rows[1].left_over);

  const std::string table =
      format_model_comparison(runs, base, {}, diag, {}, "base + jet_profile", "ekf");
  EXPECT_NE(table.find("5.27 -> 5.48"), std::string::npos) << table;
  EXPECT_NE(table.find("left over beyond the expanded uncertainty (k = 2): t70 -0.12 m/s"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace windbob::estimate
