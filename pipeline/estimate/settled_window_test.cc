// The settled summary window against runs whose still start, ramp and final
// angle are known: the reference simulator's swing, independent of the model.

#include "pipeline/estimate/settled_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pipeline/estimate/simulated_history.h"

namespace windbob::estimate {
namespace {

SimulatedRun ramped_run(double wind_m_s, double duration_s, std::uint32_t seed) {
  SimulationSpec spec;
  spec.wind = reference::ramped_wind({wind_m_s, 0}, 3.0, 1.0);  // still 3 s, ramp 1 s
  spec.duration_s = duration_s;
  spec.theta_noise_rad = 3e-4;
  spec.seed = seed;
  return simulate_history(spec);
}

double mean_over(const std::vector<double>& t, const std::vector<double>& v, double from_s) {
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= from_s) s += v[k], ++n;
  return s / n;
}

// Low wind (the slowest-damped swing) and high wind: the window starts after
// the ramp has ended (t = 4 s), within two pendulum periods of it, and the
// final level is the true angle's mean over the settled part.
TEST(SettledWindow, StartsAfterTheRamp) {
  for (double wind : {1.35, 4.35}) {
    const SimulatedRun run = ramped_run(wind, 20, 3);
    const Settling s = find_settling(run.history.t_s, run.history.theta_rad);
    ASSERT_TRUE(std::isfinite(s.settle_s)) << wind;
    std::printf("wind %.2f m/s: settled at %.2f s, final %.4f rad, band %.5f rad\n", wind,
                s.settle_s, s.final_theta_rad, s.band_rad);
    EXPECT_GE(s.settle_s, 4.0) << wind;
    EXPECT_LE(s.settle_s, 4.0 + 2 * 1.55) << wind;
    const double truth = mean_over(run.history.t_s, run.true_theta_rad, s.settle_s);
    EXPECT_NEAR(s.final_theta_rad, truth, 0.01 * truth) << wind;
    EXPECT_NEAR(s.start_theta_rad, 0.0, 3e-4) << wind;
    const SummaryWindow w = settled_window(0, run.history.t_s.back(), s.settle_s, 10);
    EXPECT_FALSE(w.short_window);
    EXPECT_DOUBLE_EQ(w.window.begin_s, run.history.t_s.back() - 10);
  }
}

// 8 s with 3 s still and a 1 s ramp leaves less than 10 s after settling:
// the window is what there is after settling, marked short.
TEST(SettledWindow, ShortRunIsSummarisedAfterSettlingAndMarked) {
  const SimulatedRun run = ramped_run(2.3, 8, 5);
  const Settling s = find_settling(run.history.t_s, run.history.theta_rad);
  ASSERT_TRUE(std::isfinite(s.settle_s));
  const SummaryWindow w = settled_window(0, run.history.t_s.back(), s.settle_s, 10);
  EXPECT_TRUE(w.short_window);
  EXPECT_DOUBLE_EQ(w.window.begin_s, s.settle_s);
  EXPECT_GE(w.window.begin_s, 4.0);
  EXPECT_DOUBLE_EQ(w.window.end_s, run.history.t_s.back());
  // Unknown settling: the run's start, still marked when short.
  const SummaryWindow u = settled_window(0, 8, std::nan(""), 10);
  EXPECT_DOUBLE_EQ(u.window.begin_s, 0);
  EXPECT_TRUE(u.short_window);
  EXPECT_THROW(settled_window(0, 8, 1, 0), std::invalid_argument);
}

// Frames without an angle: two in every five dropped → coverage 0.6; a gap
// longer than half the smoothing span leaves the trailing mean undefined there
// but does not stop settling.
TEST(SettledWindow, CoverageIsTheShareOfFramesWithAnAngle) {
  SimulatedRun run = ramped_run(3.3, 16, 7);
  std::vector<double> theta = run.history.theta_rad;
  for (std::size_t k = 0; k < theta.size(); ++k)
    if (k % 5 == 1 || k % 5 == 3) theta[k] = std::nan("");
  const TimeWindow w{run.history.t_s[100], run.history.t_s[100 + 299]};  // 300 frames
  EXPECT_DOUBLE_EQ(window_coverage(run.history.t_s, theta, w), 0.6);
  EXPECT_DOUBLE_EQ(window_coverage(run.history.t_s, run.history.theta_rad, w), 1.0);
  EXPECT_TRUE(std::isnan(window_coverage(run.history.t_s, theta, {100, 200})));
  const Settling s = find_settling(run.history.t_s, theta);
  EXPECT_GE(s.settle_s, 4.0);
  EXPECT_LE(s.settle_s, 4.0 + 2 * 1.55);
}

TEST(SettledWindow, TooFewAnglesGiveNoSettling) {
  const std::vector<double> t = {0, 0.1, 0.2}, th = {0, 0, 0};
  EXPECT_TRUE(std::isnan(find_settling(t, th).settle_s));
  EXPECT_THROW(find_settling(t, {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::estimate
