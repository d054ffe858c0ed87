// How fast the reference makes truth: one minute (1800 frames at 30 fps) of the
// free swing from 84° in still air, and of a gusty 5 m/s wind run (gusts
// linearly interpolated on a 5 ms grid, as the blower model makes them).

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "datasets/reference/reference_pendulum.h"

namespace windbob::reference {
namespace {

WindFn gusty_wind(double mean_m_s, double rms_fraction) {
  constexpr double grid_s = 0.005;
  auto gust = std::make_shared<std::vector<double>>();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0, 1);
  const double decay = std::exp(-grid_s / 0.3), rms = rms_fraction * mean_m_s;
  double g = 0;
  for (int i = 0; i < 70 / grid_s;
       ++i, g = decay * g + rms * std::sqrt(1 - decay * decay) * normal(rng))
    gust->push_back(g);
  return [=](double t) -> Eigen::Vector2d {
    if (t <= 1) return Eigen::Vector2d::Zero();
    const double x = std::min(t / grid_s, static_cast<double>(gust->size() - 2));
    const size_t i = static_cast<size_t>(x);
    const double f = x - static_cast<double>(i);
    const double ramp = t < 2 ? 0.5 - 0.5 * std::cos(std::numbers::pi * (t - 1)) : 1.0;
    return {ramp * (mean_m_s + (1 - f) * (*gust)[i] + f * (*gust)[i + 1]), 0};
  };
}

// Argument: 0 the free swing from 84° in still air; 1 the gusty 5 m/s run; 2 the
// same with added mass and buoyancy (the dw/dt term).
void BM_ReferenceOneMinute(benchmark::State& state) {
  Physics P;
  const bool free_swing = state.range(0) == 0;
  if (!free_swing) P.drag_coefficient = 0.5;
  if (state.range(0) == 2) P.added_mass_coeff = 0.5, P.buoyancy = true;
  const WindFn wind = free_swing ? steady_wind({0, 0}) : gusty_wind(5.0, 0.03);
  const double theta0_rad = free_swing ? 84 * std::numbers::pi / 180 : 0.0;
  const State init = state_from_angles(P.length_m, theta0_rad, 0, 0, 0);
  for (auto _ : state) {
    auto s = simulate(P, wind, init, 60.0, 1 / 30.0);
    benchmark::DoNotOptimize(s.back().p_m);
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferenceOneMinute)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace windbob::reference

BENCHMARK_MAIN();
