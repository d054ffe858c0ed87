// Gust intensity from the residual of a ball in gusty wind about its steady
// equilibrium: against the intensity the wind was generated with (Ornstein–
// Uhlenbeck gusts, the reference simulator), with every frame and with
// two thirds of the frames missing in short gaps, as a quarter-scale tracker
// leaves them.

#include "pipeline/diagnose/turbulence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pipeline/diagnose/simulated_campaign.h"
#include "pipeline/model/derived.h"

namespace windbob::diagnose {
namespace {

struct Series {
  std::vector<double> t, r;
};

// The settled part (after 10 s) of a 70 s run at W in gusts of `intensity`,
// minus the equilibrium angle; frames kept where keep(i).
template <class Keep>
Series gusty_run(double W, double intensity, unsigned seed, Keep keep) {
  const double fps = 30, duration = 70;
  const reference::Physics truth;
  const auto wind = testing::gusty_wind(W, 0, 0.0, 1.0, intensity, duration + 1, seed);
  const auto states =
      reference::simulate(truth, wind, reference::state_from_angles(truth.length_m, 0, 0, 0, 0),
                          duration, 1 / fps);
  const double eq = reference::equilibrium_theta_rad(truth, W);
  Series s;
  for (size_t i = 0; i < states.size(); ++i) {
    const double t = static_cast<double>(i) / fps;
    if (t < 10 || !keep(i)) continue;
    const Eigen::Vector3d& p = states[i].p_m;
    s.t.push_back(t);
    s.r.push_back(std::atan2(p.x(), -p.z()) - eq);
  }
  return s;
}

double mean_intensity(double W, bool gaps) {
  model::ParamsD P;
  double sum = 0;
  const int seeds = 3;
  for (int k = 0; k < seeds; ++k) {
    // Gaps: frames found in runs of 3 out of every 9 (gaps of 6 frames, 0.2 s).
    const Series s = gusty_run(W, 0.03, 11 + static_cast<unsigned>(k),
                               [&](size_t i) { return !gaps || i % 9 < 3; });
    const GustEstimate g = estimate_gusts(P, W, s.t, s.r, 0.0);
    EXPECT_GT(g.gain_rad, 0);
    sum += g.intensity;
  }
  return sum / seeds;
}

TEST(Turbulence, IntensityFromEveryFrame) {
  EXPECT_NEAR(mean_intensity(4.35, false), 0.03, 0.25 * 0.03);
  EXPECT_NEAR(mean_intensity(2.3, false), 0.03, 0.25 * 0.03);
}

TEST(Turbulence, IntensityWithTwoThirdsOfTheFramesMissing) {
  // A DFT over the samples present alone would read √3 × the gusts here.
  EXPECT_NEAR(mean_intensity(4.35, true), 0.03, 0.25 * 0.03);
}

}  // namespace
}  // namespace windbob::diagnose
