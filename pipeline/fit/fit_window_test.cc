// Fit windows on simulated runs whose release and wind onset are known.

#include "pipeline/fit/fit_window.h"

#include <gtest/gtest.h>

#include <numbers>

#include "pipeline/fit/test_support.h"

namespace windbob::fit {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

TEST(FitWindow, NoiseEstimateMatchesInjectedNoise) {
  reference::Physics P;
  testing::SimulatedRun s;
  s.duration_s = 5;
  s.noise_rad = 0.05 * kDeg;
  s.wind_m_s = 0;
  const RunSamples r = testing::simulate_run_samples(P, s);  // at rest
  EXPECT_NEAR(angle_noise_rad(r.t_s, r.theta_rad, 5.0), 0.05 * kDeg, 0.1 * 0.05 * kDeg);
}

TEST(FitWindow, MotionStartsAtTheRelease) {
  reference::Physics P;
  testing::SimulatedRun s;
  s.theta0_rad = 84 * kDeg;
  s.duration_s = 5;
  RunSamples r = testing::simulate_run_samples(P, s);
  EXPECT_LE(motion_start_index(r.t_s, r.theta_rad), 2u);  // moving from the first frame
  // Held still for 1 s first (30 frames): the window starts just before release.
  std::vector<double> t, th;
  for (int i = 0; i < 30; ++i) t.push_back(i / 30.0), th.push_back(r.theta_rad[0]);
  for (size_t i = 0; i < r.t_s.size(); ++i)
    t.push_back(1.0 + r.t_s[i]), th.push_back(r.theta_rad[i]);
  const size_t k = motion_start_index(t, th);
  EXPECT_GE(k, 26u);
  EXPECT_LE(k, 31u);
}

TEST(FitWindow, WindWindowStartsAfterTheRamp) {
  reference::Physics P;
  testing::SimulatedRun s;
  s.wind_m_s = 4.0;
  s.wind_start_s = 3.0;
  s.wind_ramp_s = 1.0;
  s.duration_s = 20;
  const RunSamples r = testing::simulate_run_samples(P, s);
  const size_t k = wind_window_start_index(r.t_s, r.theta_rad);
  EXPECT_GE(r.t_s[k], 4.0);  // after the ramp ends
  EXPECT_LE(r.t_s[k], 5.0);  // while the transient still rings
  // A run without deflection has no onset: a clear error, not a guess.
  testing::SimulatedRun still;
  still.duration_s = 5;
  const RunSamples z = testing::simulate_run_samples(P, still);
  EXPECT_THROW(wind_window_start_index(z.t_s, z.theta_rad), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::fit
