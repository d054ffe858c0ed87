#pragma once
// Test support: a campaign of simulated angle histories (free swing from 84°,
// wind runs after a blower ramp) with one hidden effect of the generator's
// catalogue, cut to fit windows as windbob-diagnose does. The data come from
// the model's Cartesian simulator, independent of the fit's planar integrator.

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "datasets/reference/reference_pendulum.h"
#include "datasets/reference_physics.h"
#include "pipeline/diagnose/diagnose.h"
#include "pipeline/fit/fit_window.h"
#include "pipeline/model/parameters.h"

namespace windbob::diagnose::testing {

struct CampaignSpec {
  std::string effect;  // "" for none
  double value = 0;
  double free_duration_s = 30;
  double wind_duration_s = 20;
  std::vector<double> winds_m_s = {2.0, 3.5, 5.0, 6.5};
  double fps = 30;
  double noise_deg = 0.02;
  double drag_coefficient = 0.45;
  unsigned seed = 1;
  bool cut_windows = true;  // false: whole runs, as windbob-kinematics stores them
};

// Ornstein–Uhlenbeck gusts along the wind (RMS = intensity·W, 0.3 s correlation),
// on a 5 ms grid, scaled by the blower's ramp.
inline reference::WindFn gusty_wind(double W, double Wy, double start_s, double ramp_s,
                                    double intensity, double duration_s, unsigned seed) {
  const double dt = 0.005, tau = 0.3;
  std::vector<double> g(static_cast<size_t>(duration_s / dt) + 2, 0.0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01;
  const double a = std::exp(-dt / tau), sd = intensity * W * std::sqrt(1 - a * a);
  g[0] = intensity * W * n01(rng);
  for (size_t i = 1; i < g.size(); ++i) g[i] = a * g[i - 1] + sd * n01(rng);
  const reference::WindFn ramp = reference::ramped_wind({W, Wy}, start_s, ramp_s);
  return [=](double t) -> Eigen::Vector2d {
    const Eigen::Vector2d base = ramp(t);
    const double f = W != 0 ? base.x() / W : 0;
    const double x = std::clamp(t / dt, 0.0, static_cast<double>(g.size() - 2));
    const size_t i = static_cast<size_t>(x);
    const double gust = g[i] + (x - static_cast<double>(i)) * (g[i + 1] - g[i]);
    return base + Eigen::Vector2d(f * gust, 0);
  };
}

inline std::vector<DiagnoseRun> simulated_campaign(const CampaignSpec& s,
                                                   model::ParamsD* manifest_out = nullptr) {
  model::ParamsD manifest;  // what the pipeline is told
  manifest.drag_coefficient = 0.45;
  reference::Physics nominal;  // the same standard ball as the manifest's defaults
  nominal.drag_coefficient = s.drag_coefficient;
  double time_scale = 1, azimuth = 0, turbulence = 0;
  synth::EffectValues physics_effects;
  const std::string& e = s.effect;
  if (e == "frame_rate")
    time_scale = 1 / (1 + s.value);
  else if (e == "out_of_plane")
    azimuth = s.value * std::numbers::pi / 180;
  else if (e == "turbulence")
    turbulence = s.value;
  else if (!e.empty())
    physics_effects[e] = s.value;
  // The generator's own mapping of each effect to its physical term.
  const reference::Physics truth = synth::with_physics_effects(nominal, physics_effects);
  if (manifest_out) *manifest_out = manifest;

  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.noise_deg * std::numbers::pi / 180);
  std::vector<DiagnoseRun> out;
  auto add = [&](const std::string& id, double theta0, double W, double duration) {
    const double start = 2.0, ramp = 1.0;
    const reference::WindFn wind =
        W == 0 ? reference::steady_wind({0, 0})
               : gusty_wind(W * std::cos(azimuth), W * std::sin(azimuth), start, ramp, turbulence,
                            duration * time_scale + 1, s.seed + static_cast<unsigned>(W * 100));
    const auto states =
        reference::simulate(truth, wind,
                            reference::state_from_angles(truth.length_m, theta0, 0, 0, 0),
                            duration * time_scale, time_scale / s.fps);
    std::vector<double> t, th, ph;
    for (size_t k = 0; k < states.size(); ++k) {
      const Eigen::Vector3d& p = states[k].p_m;
      t.push_back(static_cast<double>(k) / s.fps);
      th.push_back(std::atan2(p.x(), -p.z()) + noise(rng));
      ph.push_back(std::atan2(p.y(), p.x()) + noise(rng) * 10);  // φ is far noisier than θ
    }
    const size_t i0 = !s.cut_windows ? 0
                      : W == 0       ? fit::motion_start_index(t, th)
                                     : fit::wind_window_start_index(t, th);
    DiagnoseRun r;
    r.samples.run_id = id;
    r.samples.wind_run = W != 0;
    r.samples.wind_guess_m_s = W * 0.9;
    r.samples.t_s.assign(t.begin() + static_cast<long>(i0), t.end());
    r.samples.theta_rad.assign(th.begin() + static_cast<long>(i0), th.end());
    r.phi_rad.assign(ph.begin() + static_cast<long>(i0), ph.end());
    out.push_back(std::move(r));
  };
  add("free", 84 * std::numbers::pi / 180, 0, s.free_duration_s);
  for (double W : s.winds_m_s) {
    std::string id = std::to_string(static_cast<int>(W * 10));
    id.insert(id.begin(), 'w');  // (avoids GCC 12's false -Wrestrict on "w" + string)
    add(id, 0, W, s.wind_duration_s);
  }
  return out;
}

}  // namespace windbob::diagnose::testing
