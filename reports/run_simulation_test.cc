// The simulated overlay of a run: the blower's ramp placed where the measured
// angle rises, against a run the model itself made with a known ramp start.

#include "reports/run_simulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/model/simulator.h"

namespace windbob::reports {
namespace {

store::AngleTrack track_of(const model::ParamsD& P, double wind, double start_s, double ramp_s,
                           double duration_s) {
  const auto samples =
      model::simulate(P, model::ramped_wind({wind, 0}, start_s, ramp_s),
                      model::state_from_spherical(P.length_m, 0, 0, 0, 0), duration_s, 1.0 / 30);
  store::AngleTrack t;
  for (const auto& s : samples) {
    t.frame.push_back(static_cast<std::int64_t>(t.frame.size()));
    t.t_s.push_back(s.t_s);
    t.theta_rad.push_back(std::atan2(s.p_m.x(), -s.p_m.z()));
    t.theta_dot_rad_s.push_back(NAN);
    t.theta_ddot_rad_s2.push_back(NAN);
  }
  return t;
}

TEST(RunSimulation, PlacesTheRampWhereTheMeasuredAngleRises) {
  const model::ParamsD P;
  for (double start : {1.5, 3.0}) {
    const store::AngleTrack track = track_of(P, 4.0, start, 1.0, 14);
    const SimulatedRun sim = simulate_like_run(P, track, 4.0, 1.0);
    EXPECT_NEAR(sim.wind_start_s, start, 1.0 / 30) << start;
    double sum2 = 0;
    for (std::size_t k = 0; k < track.size(); ++k)
      sum2 += std::pow(sim.theta_rad[k] - track.theta_rad[k], 2);
    EXPECT_LT(std::sqrt(sum2 / track.size()) * 180 / M_PI, 0.1) << start;
    ASSERT_EQ(sim.t_s, track.t_s);
  }
}

TEST(RunSimulation, StillAirStaysAtRestAndWindowStatsAreExact) {
  const model::ParamsD P;
  const store::AngleTrack track = track_of(P, 0.0, 1.0, 1.0, 5);
  const SimulatedRun sim = simulate_like_run(P, track, 0.0);
  for (double th : sim.theta_rad) EXPECT_NEAR(th, 0, 1e-12);

  store::AngleTrack t;
  t.t_s = {0, 1, 2, 3, 4};
  t.theta_rad = {9, 9, 1, NAN, 3};  // last 2 s: 1, NaN, 3
  const WindowStats w = last_window_theta(t, 2.0);
  EXPECT_EQ(w.n, 2);
  EXPECT_DOUBLE_EQ(w.mean, 2.0);
  EXPECT_DOUBLE_EQ(w.std, std::sqrt(2.0));
}

}  // namespace
}  // namespace windbob::reports
