#pragma once
// The wind a blower makes at the ball: off until start_s, a smooth cosine ramp to
// the mean vector over ramp_s, plus gusts. Gusts are two independent
// Ornstein–Uhlenbeck processes (first-order low-passed white noise, the simplest
// model of turbulence with a finite correlation time): along the mean wind with
// RMS = intensity · |mean|, across it (horizontal) with half that RMS, both with
// a 0.3 s correlation time. Sampled on a 5 ms grid, linearly interpolated, and
// scaled by the ramp so still air is still. Seeded: the same seed, the same gusts.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "pipeline/model/simulator.h"

namespace windbob::synth {

struct BlowerWindSpec {
  Eigen::Vector2d mean_m_s = Eigen::Vector2d::Zero();  // steady wind once ramped up
  double start_s = 0, ramp_s = 0;
  double turbulence_intensity = 0;  // gust RMS along the wind / |mean|
  double cross_ratio = 0.5;         // cross-wind RMS / along-wind RMS
  double correlation_s = 0.3;
  double end_s = 60;  // gusts are generated up to here (held after)
  uint64_t seed = 1;
};

class BlowerWind {
 public:
  explicit BlowerWind(const BlowerWindSpec& spec);
  Eigen::Vector2d at(double t_s) const;
  model::WindFunction function() const;  // shares this object's gust series
  const BlowerWindSpec& spec() const { return spec_; }

 private:
  static constexpr double kGridS = 0.005;
  BlowerWindSpec spec_;
  std::vector<Eigen::Vector2d> gust_m_s_;  // on the grid, starting at t = 0
};

// Mean and standard deviation of each component over [t0, t1] (sampled at 1 ms).
struct WindStats {
  Eigen::Vector2d mean_m_s = Eigen::Vector2d::Zero(), std_m_s = Eigen::Vector2d::Zero();
  double speed_mean_m_s = 0, speed_std_m_s = 0;
};
WindStats wind_stats(const BlowerWind& wind, double t0_s, double t1_s);

}  // namespace windbob::synth
