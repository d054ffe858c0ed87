#pragma once
// Test helper: ball tracks with known truth, by simulating the model and
// projecting through a side-on camera (optionally held still at the initial
// state first, as a hand holds a free swing before releasing it) with a given pivot, scale, roll,
// downwind direction and detection noise (seeded).

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "pipeline/kinematics/ball_track.h"
#include "pipeline/model/simulator.h"

namespace windbob::kinematics::testing {

struct SyntheticCamera {
  double pivot_x_px = 960, pivot_y_px = 100;
  double pixels_per_m = 1200;
  double roll_rad = 0;    // image rotated by this about the pivot
  int downwind_sign = 1;  // +1: wind blows towards image +x
  double noise_px = 0.1;
  double radius_px = 24;
};

struct SyntheticRun {
  RunTrack track;
  std::vector<double> theta_true_rad, theta_dot_true_rad_s;
};

inline SyntheticRun synthetic_run(const std::string& id, const std::string& kind, double wind_m_s,
                                  double theta0_rad, double duration_s, double fps,
                                  const SyntheticCamera& cam, unsigned seed,
                                  double wind_start_s = 2.0, double hold_s = 0.0) {
  model::ParamsD params;
  params.length_m = 0.62;
  const auto wind = model::ramped_wind({wind_m_s, 0}, wind_start_s, 1.0);
  const auto samples =
      model::simulate(params, wind,
                      model::state_from_spherical(params.length_m, theta0_rad, 0, 0, 0), duration_s,
                      1.0 / fps);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, cam.noise_px);
  SyntheticRun out;
  out.track.run_id = id;
  out.track.kind = kind;
  const double c = std::cos(cam.roll_rad), s = std::sin(cam.roll_rad);
  // Held still at the initial state for hold_s (a hand before the release).
  const int n_hold = static_cast<int>(std::lround(hold_s * fps));
  for (int k = 0; k < n_hold + static_cast<int>(samples.size()); ++k) {
    model::Sample m = samples[std::max(0, k - n_hold)];
    m.t_s = k / fps;
    // Camera axes before roll: image x along ±wind, image y down.
    const double u = cam.downwind_sign * m.p_m.x() * cam.pixels_per_m;
    const double v = -m.p_m.z() * cam.pixels_per_m;
    BallSample b;
    b.frame = static_cast<std::int64_t>(k);
    b.t_s = m.t_s;
    b.seen = true;
    b.x_px = cam.pivot_x_px + c * u - s * v + noise(rng);
    b.y_px = cam.pivot_y_px + s * u + c * v + noise(rng);
    b.radius_px = cam.radius_px;
    out.track.samples.push_back(b);
    // Truth θ signed downwind: planar motion along x, θ > 0 where x > 0.
    out.theta_true_rad.push_back(std::atan2(m.p_m.x(), -m.p_m.z()));
    out.theta_dot_true_rad_s.push_back((m.p_m.z() * m.v_m_s.x() - m.p_m.x() * m.v_m_s.z()) /
                                       m.p_m.squaredNorm() * -1.0);
  }
  return out;
}

}  // namespace windbob::kinematics::testing
