// Fourth-difference noise against white noise of known σ riding on a swing.

#include "pipeline/signal/noise_floor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace windbob::signal {
namespace {

TEST(NoiseFloor, WhiteNoiseOnASwingIsMeasuredAndTheSwingIsNot) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 1e-3);
  std::vector<double> x;
  for (int k = 0; k < 3000; ++k)  // a 0.3 rad swing at 0.65 Hz, 30 fps
    x.push_back(0.3 * std::sin(2 * M_PI * 0.65 * k / 30.0) + noise(rng));
  // 3000 samples: the estimate's relative error is ≈ 1/√(2·3000/…) ≲ 3 %.
  EXPECT_NEAR(fourth_difference_sigma(x), 1e-3, 0.05e-3);
  EXPECT_NEAR(robust_fourth_difference_sigma(x), 1e-3, 0.08e-3);
  // Gaps and a few glitches: the robust one does not move, the plain one does.
  for (int k = 100; k < 3000; k += 97) x[k] = std::nan("");
  std::vector<double> glitched = x;
  for (int k = 50; k < 3000; k += 301) glitched[k] += 0.05;
  EXPECT_NEAR(robust_fourth_difference_sigma(glitched), 1e-3, 0.1e-3);
  std::vector<double> clean;
  for (int k = 0; k < 3000; ++k) clean.push_back(0.3 * std::sin(2 * M_PI * 0.65 * k / 30.0));
  EXPECT_LT(fourth_difference_sigma(clean), 1e-4);
  EXPECT_EQ(fourth_difference_sigma({1, 2, 3}), 0);
  EXPECT_TRUE(std::isnan(robust_fourth_difference_sigma({1, 2, 3, 4, 5, 6})));
}

}  // namespace
}  // namespace windbob::signal
